# Paper 000's timing claims on the test split (paper/claims/000.yaml: parallel_faster,
# speedup_grows_with_frames): sift_fpfh_icp serial vs 2 threads in one process, 3 repeats, at 2 frames and
# at the most frames each test unit has at every 5th frame (synthetic test seeds 100-102: 40, as Table I;
# fr1/xyz frames 120-239: 24; tum_fr1_xyz_240_339: 20). A dataset is named UNIT__nNN.
name: claims_paper000_speedup
seed: 1
threads: [1, 2]
repeats: 3
allocator: {trim_threshold: 1073741824, mmap_threshold: 33554432}
datasets:
  - {name: fr1_xyz_120_240__n02, data: tum_fr1_xyz, stride: 5, frames: "120:130"}
  - {name: fr1_xyz_120_240__n24, data: tum_fr1_xyz, stride: 5, frames: "120:240"}
  - {name: fr1_xyz_240_339__n02, data: tum_fr1_xyz_240_339, stride: 5, frames: "0:10"}
  - {name: fr1_xyz_240_339__n20, data: tum_fr1_xyz_240_339, stride: 5}
  - {name: synthetic_s100__n02, synthetic: {scene: room-7x10, trajectory: handheld, frames: 200, seed: 100}, stride: 5, frames: "0:10"}
  - {name: synthetic_s100__n40, synthetic: {scene: room-7x10, trajectory: handheld, frames: 200, seed: 100}, stride: 5}
  - {name: synthetic_s101__n02, synthetic: {scene: room-7x10, trajectory: handheld, frames: 200, seed: 101}, stride: 5, frames: "0:10"}
  - {name: synthetic_s101__n40, synthetic: {scene: room-7x10, trajectory: handheld, frames: 200, seed: 101}, stride: 5}
  - {name: synthetic_s102__n02, synthetic: {scene: room-7x10, trajectory: handheld, frames: 200, seed: 102}, stride: 5, frames: "0:10"}
  - {name: synthetic_s102__n40, synthetic: {scene: room-7x10, trajectory: handheld, frames: 200, seed: 102}, stride: 5}
methods:
  - method: sift_fpfh_icp
profiles:   # scripts/reproduce.py --quick
  quick: {repeats: 1, datasets: [fr1_xyz_240_339__n02, fr1_xyz_240_339__n20]}
