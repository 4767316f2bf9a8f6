# Paper 002's depth check on real test data (paper/claims/002.yaml: depth_check_keeps_half): the share of
# SIFT descriptor matches that keep a valid depth, every 5th frame of two disjoint fr1/xyz test chunks.
name: claims_paper002_depth
seed: 1
threads: [2]
success: {max_trans_cm: 5, max_rot_deg: 2}
datasets:
  - {name: fr1_xyz_120_240, data: tum_fr1_xyz, stride: 5, frames: "120:240"}
  - {name: fr1_xyz_240_339, data: tum_fr1_xyz_240_339, stride: 5}
methods:
  - method: sift_projection
profiles:   # scripts/reproduce.py --quick
  quick: {datasets: [fr1_xyz_240_339], max_frames: 8}
