# Tuning sweep: sift_fpfh_icp's measured defaults (voxel leaf, RANSAC threshold, ICP source
# voxel) on the tune split only (experiments/splits.yaml), one parameter at a time around the defaults:
# every 5th frame (paper 000's protocol), every frame (the CI gate's use) and a synthetic tune sequence.
#
# Not applied: on these three datasets the rule picks voxel_leaf = 1.5 cm (score 1.000 vs 1.083 at 2 cm, the
# edge of the sweep), while on fr1/xyz every 5th frame alone, the first sweep and paper 000's protocol, it
# picked 2 cm (3 -> 2 cm was applied from that first sweep). Each dataset's ATE is non-monotonic in the
# leaf (synthetic: 7.0 / 7.6 / 23.5 / 7.2 cm at 1.5 / 2 / 3 / 4 cm), so no value is robustly best, and
# 1.5 cm doubles the per-frame time (296 vs 153 ms at 3 cm). It also misses the method's standing target
# on all of fr1/xyz every 5th frame (5.96 cm, tests/test_sift_fpfh_icp.cpp, > 5 cm), a check that includes
# test-split frames: keeping 2 cm is therefore a decision informed by test data, and is said so here.
#   build/rgbd-bench run experiments/tuning/sift_fpfh_icp.yaml --output results/tuning/sift_fpfh_icp
#   /usr/bin/python3 scripts/tuning_report.py results/tuning/sift_fpfh_icp
name: tuning_sift_fpfh_icp
seed: 1
threads: [2]
repeats: 1
success: {max_trans_cm: 5, max_rot_deg: 2}
datasets:
  - {name: fr1_xyz_tune_stride5, data: tum_fr1_xyz, frames: "0:120", stride: 5}
  - {name: fr1_xyz_tune_0_60, data: tum_fr1_xyz, frames: "0:60"}
  - name: synthetic_tune_handheld
    synthetic: {scene: room-4x5, trajectory: handheld, frames: 30, seed: 7}
methods:
  - {method: sift_fpfh_icp, sweep: {parameter: voxel_leaf, values: [0.015, 0.02, 0.03, 0.04]}}
  - {method: sift_fpfh_icp, sweep: {parameter: ransac_threshold, values: [0.03, 0.05, 0.08]}}
  - {method: sift_fpfh_icp, sweep: {parameter: icp_source_voxel, values: [0.03, 0.04, 0.05]}}
