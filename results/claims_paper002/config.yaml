# Paper 002's claims on the test split (paper/claims/002.yaml): the room of experiments/paper002_table1.yaml
# (7 m x 10 m, the camera turning in place, through the Kinect model, every frame fused) at test seeds
# 100-102, the published pipeline; then `rgbd-bench room-width` (ten places per pair of opposite walls).
name: claims_paper002
seed: 1
threads: 1
allocator: {trim_threshold: 1073741824, mmap_threshold: 33554432}
success: {max_trans_cm: 5, max_rot_deg: 2}
map: {min_translation: 0.0, voxel: 0.02, max_depth: 6.0}
datasets:
  - {name: room_7x10_rotate_s100, synthetic: {scene: room-7x10, sensor: kinect, trajectory: rotate, frames: 60, seed: 100}}
  - {name: room_7x10_rotate_s101, synthetic: {scene: room-7x10, sensor: kinect, trajectory: rotate, frames: 60, seed: 101}}
  - {name: room_7x10_rotate_s102, synthetic: {scene: room-7x10, sensor: kinect, trajectory: rotate, frames: 60, seed: 102}}
methods:
  - method: sift_projection
profiles:   # scripts/reproduce.py --quick
  quick: {datasets: [room_7x10_rotate_s100], max_frames: 20}
