# Paper 002's claims on the test split (paper/claims/002.yaml): the room of Table 1, 7 x 10 m, rendered
# through the Kinect model with the camera rotating in place (experiments/paper002_table1.yaml's scene),
# ten fresh synthetic test seeds (105-114), on one thread. `rgbd-bench room-width` measures the widths of the
# published pipeline's map; the depth check's counts come from its pairs; Open3D's FPFH + RANSAC + ICP on
# the 3D data alone is the [12] the paper compares its method with (sec. 3.5), on the same pairs.
name: claims_paper002
seed: 1
threads: 1
allocator: {trim_threshold: 1073741824, mmap_threshold: 33554432}
success: {max_trans_cm: 5, max_rot_deg: 2}
map: {min_translation: 0.0, voxel: 0.02, max_depth: 6.0}
datasets:
  - {name: room_7x10_rotate_s105, synthetic: {scene: room-7x10, sensor: kinect, trajectory: rotate, frames: 60, seed: 105}}
  - {name: room_7x10_rotate_s106, synthetic: {scene: room-7x10, sensor: kinect, trajectory: rotate, frames: 60, seed: 106}}
  - {name: room_7x10_rotate_s107, synthetic: {scene: room-7x10, sensor: kinect, trajectory: rotate, frames: 60, seed: 107}}
  - {name: room_7x10_rotate_s108, synthetic: {scene: room-7x10, sensor: kinect, trajectory: rotate, frames: 60, seed: 108}}
  - {name: room_7x10_rotate_s109, synthetic: {scene: room-7x10, sensor: kinect, trajectory: rotate, frames: 60, seed: 109}}
  - {name: room_7x10_rotate_s110, synthetic: {scene: room-7x10, sensor: kinect, trajectory: rotate, frames: 60, seed: 110}}
  - {name: room_7x10_rotate_s111, synthetic: {scene: room-7x10, sensor: kinect, trajectory: rotate, frames: 60, seed: 111}}
  - {name: room_7x10_rotate_s112, synthetic: {scene: room-7x10, sensor: kinect, trajectory: rotate, frames: 60, seed: 112}}
  - {name: room_7x10_rotate_s113, synthetic: {scene: room-7x10, sensor: kinect, trajectory: rotate, frames: 60, seed: 113}}
  - {name: room_7x10_rotate_s114, synthetic: {scene: room-7x10, sensor: kinect, trajectory: rotate, frames: 60, seed: 114}}
methods:
  - method: sift_projection
  - method: open3d_fpfh_ransac_icp
profiles:   # scripts/reproduce.py --quick
  quick: {datasets: [room_7x10_rotate_s105], max_frames: 20}
