# Paper 000 Fig. 4 on the test split (paper/claims/000.yaml: fpfh_more_accurate): FPFH correspondences vs
# SIFT keypoint positions, the same pairs, every 5th frame, on five test units: fr1/xyz frames 120-239,
# tum_fr1_xyz_240_339 and synthetic test seeds 100-102 (the Table I scene and path). The third method is ICP
# alone from the identity on the same pairs (sec. VII, ransac_guess_helps: the RANSAC guess improves ICP).
name: claims_paper000_fig4
seed: 1
threads: [2]
allocator: {trim_threshold: 1073741824, mmap_threshold: 33554432}
datasets:
  - {name: fr1_xyz_120_240, data: tum_fr1_xyz, stride: 5, frames: "120:240"}
  - {name: fr1_xyz_240_339, data: tum_fr1_xyz_240_339, stride: 5}
  - {name: synthetic_s100, synthetic: {scene: room-7x10, trajectory: handheld, frames: 200, seed: 100}, stride: 5}
  - {name: synthetic_s101, synthetic: {scene: room-7x10, trajectory: handheld, frames: 200, seed: 101}, stride: 5}
  - {name: synthetic_s102, synthetic: {scene: room-7x10, trajectory: handheld, frames: 200, seed: 102}, stride: 5}
methods:
  - {method: sift_fpfh_icp, label: sift_fpfh_icp_fpfh}
  - {method: sift_fpfh_icp, label: sift_fpfh_icp_sift_xyz, params: {correspondences: sift_xyz}}
  - {method: sift_fpfh_icp, label: sift_fpfh_icp_identity, params: {initial_guess: identity}}
profiles:   # scripts/reproduce.py --quick
  quick: {datasets: [fr1_xyz_240_339], max_frames: 8}
