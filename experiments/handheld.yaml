# The default synthetic hand-held sequence (`rgbd-bench generate` with no options: desk-7x10, the `scan`
# path with fr1/desk's motion, the Kinect model, 120 frames) at stride 5, as the realism target reads:
# `sift_fpfh_icp` should register >= 70% of its pairs within 5 cm / 2 deg. Seed 1 is generate's default and
# a tune seed (experiments/splits.yaml); seeds 100-104 are test seeds, reported apart (split column). No
# value of the path, the scene or the sensor was chosen from a method's result on these sequences: the
# path's speeds and distance come from fr1/desk's recording (harness/synth/camera_paths.cpp).
# The other paper methods and two Open3D baselines run beside it, for context.
name: handheld
seed: 1
threads: [2]
allocator: {trim_threshold: 1073741824, mmap_threshold: 33554432}
repeats: 1
success: {max_trans_cm: 5, max_rot_deg: 2}
datasets:
  - {name: scan_seed1, synthetic: {scene: desk-7x10, sensor: kinect, trajectory: scan, frames: 120, seed: 1}, stride: 5}
  - {name: scan_seed100, synthetic: {scene: desk-7x10, sensor: kinect, trajectory: scan, frames: 120, seed: 100}, stride: 5}
  - {name: scan_seed101, synthetic: {scene: desk-7x10, sensor: kinect, trajectory: scan, frames: 120, seed: 101}, stride: 5}
  - {name: scan_seed102, synthetic: {scene: desk-7x10, sensor: kinect, trajectory: scan, frames: 120, seed: 102}, stride: 5}
  - {name: scan_seed103, synthetic: {scene: desk-7x10, sensor: kinect, trajectory: scan, frames: 120, seed: 103}, stride: 5}
  - {name: scan_seed104, synthetic: {scene: desk-7x10, sensor: kinect, trajectory: scan, frames: 120, seed: 104}, stride: 5}
methods:
  - method: sift_fpfh_icp
  - method: sift_projection
  - method: micp
  - method: surf_ndt
  - method: harris_surf_constrained
  - method: open3d_rgbd_odometry
  - method: open3d_fpfh_ransac_icp
