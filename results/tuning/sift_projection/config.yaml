# Tuning sweep: sift_projection's descriptor distance delta (paper eq 6 gives no value) on the
# tune split only (experiments/splits.yaml). One default serves both configurations the project runs, the
# paper's affine fit (no outlier rejection) and rigid + RANSAC, so both are swept (labels
# sift_projection[VARIANT]@delta=VALUE; runs.csv's sweep_of names the variant), each (variant, dataset) one
# column of the rule's score.
#   build/rgbd-bench run experiments/tuning/sift_projection.yaml --output results/tuning/sift_projection
#   /usr/bin/python3 scripts/tuning_report.py results/tuning/sift_projection
name: tuning_sift_projection
seed: 1
threads: [2]
repeats: 1
success: {max_trans_cm: 5, max_rot_deg: 2}
datasets:
  - {name: fr1_xyz_tune_stride5, data: tum_fr1_xyz, frames: "0:120", stride: 5}
  - name: synthetic_tune_rotate
    synthetic: {scene: room-7x10, trajectory: rotate, frames: 60, seed: 5}
methods:
  - {method: sift_projection, label: "sift_projection[affine]", sweep: {parameter: delta, values: [30, 40, 50, 60, 80, 100, 150, 200]}}
  - method: sift_projection
    label: "sift_projection[rigid_ransac]"
    params: {estimator: rigid, ransac: true}
    sweep: {parameter: delta, values: [30, 40, 50, 60, 80, 100, 150, 200]}
