# Paper 004's sec. 7.2 claims on the test split (paper/claims/004.yaml): whole hand-held sequences of the
# synthetic scene of experiments/paper004_sequences.yaml with the pose graph, ten fresh synthetic test seeds
# (105-114), at 2 threads; `rgbd-bench cloud-error` compares the cloud placed with the estimated poses with
# the same cloud placed with the true ones (cloud_error_x, cloud_error_y); the cells' times per frame judge
# real_time.
name: claims_paper004_sequences
seed: 4
threads: [2]
allocator: {trim_threshold: 1073741824, mmap_threshold: 33554432}
success: {max_trans_cm: 5, max_rot_deg: 2}
datasets:
  - {name: synthetic_s105, synthetic: {scene: room-4x5, trajectory: handheld, frames: 100, seed: 105}}
  - {name: synthetic_s106, synthetic: {scene: room-4x5, trajectory: handheld, frames: 100, seed: 106}}
  - {name: synthetic_s107, synthetic: {scene: room-4x5, trajectory: handheld, frames: 100, seed: 107}}
  - {name: synthetic_s108, synthetic: {scene: room-4x5, trajectory: handheld, frames: 100, seed: 108}}
  - {name: synthetic_s109, synthetic: {scene: room-4x5, trajectory: handheld, frames: 100, seed: 109}}
  - {name: synthetic_s110, synthetic: {scene: room-4x5, trajectory: handheld, frames: 100, seed: 110}}
  - {name: synthetic_s111, synthetic: {scene: room-4x5, trajectory: handheld, frames: 100, seed: 111}}
  - {name: synthetic_s112, synthetic: {scene: room-4x5, trajectory: handheld, frames: 100, seed: 112}}
  - {name: synthetic_s113, synthetic: {scene: room-4x5, trajectory: handheld, frames: 100, seed: 113}}
  - {name: synthetic_s114, synthetic: {scene: room-4x5, trajectory: handheld, frames: 100, seed: 114}}
methods:
  - {method: harris_surf_constrained, label: harris_surf_constrained_graph}
profiles:   # scripts/reproduce.py --quick
  quick: {datasets: [synthetic_s105], max_frames: 30}
