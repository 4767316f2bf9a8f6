# Tuning sweep: paper 004's estimator threshold T, chosen on tune-split pairs
# (experiments/splits.yaml) instead of the 80 evaluation pairs of experiments/paper004_outliers.yaml.
# Rule (scripts/paper004_threshold.py): the largest T, up to the 3 cm that defines an outlier, at which
# constrained matching + RANSAC keeps at most 1% outliers (a kept match more than 3 cm off under the true
# motion): a larger T keeps more true matches, 1% is the reproduction's target, and a T above the outlier
# distance would call outliers inliers by definition. Pairs: fr1/xyz frames 0-119 every 5th frame, and a
# synthetic tune sequence (seed 6).
#   build/rgbd-bench pairwise experiments/tuning/paper004_threshold.yaml --output results/tuning/paper004_threshold
#   /usr/bin/python3 scripts/paper004_threshold.py results/tuning/paper004_threshold
name: tuning_paper004_threshold
seed: 4
threads: [2]
success: {max_trans_cm: 5, max_rot_deg: 2, outlier_cm: 3}
pairwise:
  pairs: 40
  gap: 1
  draws: 1
  magnitudes: [{trans_m: 0, rot_deg: 0}]
datasets:
  - {name: fr1_xyz_tune_stride5, data: tum_fr1_xyz, frames: "0:120", stride: 5}
  - name: synthetic_tune_handheld
    synthetic: {scene: room-4x5, trajectory: handheld, frames: 21, seed: 6}
methods:
  - {method: harris_surf_constrained, label: constrained_ransac, sweep: {parameter: inlier_threshold_m, values: [0.015, 0.02, 0.025, 0.03]}}
  - {method: harris_surf_constrained, label: plain_ransac, params: {matcher: plain}, sweep: {parameter: inlier_threshold_m, values: [0.02, 0.03]}}
