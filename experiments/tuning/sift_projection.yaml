# Tuning sweep (issue 21): sift_projection's descriptor distance delta (paper eq 6 gives no value) on the
# tune split only (experiments/splits.yaml). One default serves both configurations the project runs, the
# paper's affine fit (no outlier rejection) and rigid + RANSAC, so both are swept: labels
# sift_projection[VARIANT]@delta=VALUE, each (variant, dataset) one column of the rule's score.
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
  - {method: sift_projection, label: "sift_projection[affine]@delta=30", params: {delta: 30}}
  - {method: sift_projection, label: "sift_projection[affine]@delta=40", params: {delta: 40}}
  - {method: sift_projection, label: "sift_projection[affine]@delta=50", params: {delta: 50}}
  - {method: sift_projection, label: "sift_projection[affine]@delta=60", params: {delta: 60}}
  - {method: sift_projection, label: "sift_projection[affine]@delta=80", params: {delta: 80}}
  - {method: sift_projection, label: "sift_projection[affine]@delta=100", params: {delta: 100}}
  - {method: sift_projection, label: "sift_projection[affine]@delta=150", params: {delta: 150}}
  - {method: sift_projection, label: "sift_projection[affine]@delta=200", params: {delta: 200}}
  - {method: sift_projection, label: "sift_projection[rigid_ransac]@delta=30", params: {delta: 30, estimator: rigid, ransac: true}}
  - {method: sift_projection, label: "sift_projection[rigid_ransac]@delta=40", params: {delta: 40, estimator: rigid, ransac: true}}
  - {method: sift_projection, label: "sift_projection[rigid_ransac]@delta=50", params: {delta: 50, estimator: rigid, ransac: true}}
  - {method: sift_projection, label: "sift_projection[rigid_ransac]@delta=60", params: {delta: 60, estimator: rigid, ransac: true}}
  - {method: sift_projection, label: "sift_projection[rigid_ransac]@delta=80", params: {delta: 80, estimator: rigid, ransac: true}}
  - {method: sift_projection, label: "sift_projection[rigid_ransac]@delta=100", params: {delta: 100, estimator: rigid, ransac: true}}
  - {method: sift_projection, label: "sift_projection[rigid_ransac]@delta=150", params: {delta: 150, estimator: rigid, ransac: true}}
  - {method: sift_projection, label: "sift_projection[rigid_ransac]@delta=200", params: {delta: 200, estimator: rigid, ransac: true}}
