# Tuning sweep (issue 21): sift_fpfh_icp's measured defaults (voxel leaf, RANSAC threshold, ICP source
# voxel) on the tune split only (experiments/splits.yaml), one parameter at a time around the defaults:
# every 5th frame (paper 000's protocol), every frame (the CI gate's use) and a synthetic tune sequence.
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
  - {method: sift_fpfh_icp, label: "sift_fpfh_icp@voxel_leaf=0.015", params: {voxel_leaf: 0.015}}
  - {method: sift_fpfh_icp, label: "sift_fpfh_icp@voxel_leaf=0.02", params: {voxel_leaf: 0.02}}
  - {method: sift_fpfh_icp, label: "sift_fpfh_icp@voxel_leaf=0.03", params: {voxel_leaf: 0.03}}
  - {method: sift_fpfh_icp, label: "sift_fpfh_icp@voxel_leaf=0.04", params: {voxel_leaf: 0.04}}
  - {method: sift_fpfh_icp, label: "sift_fpfh_icp@ransac_threshold=0.03", params: {ransac_threshold: 0.03}}
  - {method: sift_fpfh_icp, label: "sift_fpfh_icp@ransac_threshold=0.05", params: {ransac_threshold: 0.05}}
  - {method: sift_fpfh_icp, label: "sift_fpfh_icp@ransac_threshold=0.08", params: {ransac_threshold: 0.08}}
  - {method: sift_fpfh_icp, label: "sift_fpfh_icp@icp_source_voxel=0.03", params: {icp_source_voxel: 0.03}}
  - {method: sift_fpfh_icp, label: "sift_fpfh_icp@icp_source_voxel=0.04", params: {icp_source_voxel: 0.04}}
  - {method: sift_fpfh_icp, label: "sift_fpfh_icp@icp_source_voxel=0.05", params: {icp_source_voxel: 0.05}}
