# Tuning sweep: harris_surf_constrained's measured defaults on the tune split only
# (experiments/splits.yaml): the Harris quality, the corner noise of the noise-weighted fit, the pose fit
# and the loop-closure rule, one at a time around the defaults, with the pose graph on. The estimator
# threshold T is paper 004's outlier criterion and has its own rule and sweep: paper004_threshold.yaml.
#   build/rgbd-bench run experiments/tuning/harris_surf_constrained.yaml --output results/tuning/harris_surf_constrained
#   /usr/bin/python3 scripts/tuning_report.py results/tuning/harris_surf_constrained
name: tuning_harris_surf_constrained
seed: 4
threads: [2]
repeats: 1
success: {max_trans_cm: 5, max_rot_deg: 2}
datasets:
  - {name: fr1_xyz_tune, data: tum_fr1_xyz, frames: "0:120"}
  - name: synthetic_tune_handheld
    synthetic: {scene: room-7x10, trajectory: handheld, frames: 60, seed: 3}
methods:
  - {method: harris_surf_constrained, sweep: {parameter: harris_quality, values: [0.001, 0.01]}}
  - {method: harris_surf_constrained, sweep: {parameter: pixel_sigma, values: [0.5, 1]}}
  - {method: harris_surf_constrained, sweep: {parameter: pose_fit, values: [umeyama, noise_weighted]}}
  - {method: harris_surf_constrained, sweep: {parameter: loop_min_inliers, values: [15, 25]}}
  - {method: harris_surf_constrained, sweep: {parameter: loop_candidates, values: [5, 50]}}
