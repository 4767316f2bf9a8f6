# Paper 004 sec. 7.2 on the test split (paper/claims/004.yaml: cloud_error_x, cloud_error_y): the pose-graph
# pipeline over whole sequences (two disjoint fr1/xyz test chunks; the synthetic scene of
# experiments/paper004_sequences.yaml at test seeds 100-102); then `rgbd-bench cloud-error`.
name: claims_paper004_sequences
seed: 4
threads: [2]
allocator: {trim_threshold: 1073741824, mmap_threshold: 33554432}
success: {max_trans_cm: 5, max_rot_deg: 2}
datasets:
  - {name: fr1_xyz_120_240, data: tum_fr1_xyz, frames: "120:240"}
  - {name: fr1_xyz_240_339, data: tum_fr1_xyz_240_339}
  - {name: synthetic_s100, synthetic: {scene: room-4x5, trajectory: handheld, frames: 100, seed: 100}}
  - {name: synthetic_s101, synthetic: {scene: room-4x5, trajectory: handheld, frames: 100, seed: 101}}
  - {name: synthetic_s102, synthetic: {scene: room-4x5, trajectory: handheld, frames: 100, seed: 102}}
methods:
  - {method: harris_surf_constrained, label: harris_surf_constrained_graph}
profiles:   # scripts/reproduce.py --quick
  quick: {datasets: [fr1_xyz_240_339], max_frames: 30}
