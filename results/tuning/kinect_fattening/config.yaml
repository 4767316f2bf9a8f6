# Tuning the Kinect model's foreground fattening (kinect_model.hpp, fattening_px) on the tune split only
# (experiments/splits.yaml): every method of experiments/realism.yaml on fr1/xyz frames 0-119 and on the
# synthetic desk sequence of seed 1 (a tune seed) with fattening_px 0, 2 and 4 (a 9 px correlation window
# fattens by up to ~4 px), each at stride 5, 24 frames. `rgbd-bench realism` on each synthetic folder
# against frames 0:120 gives the missing depth near edges and the two rank correlations the value is
# chosen by; the test half (realism.yaml: seed 100, frames 120-239) is run only after the choice.
# A record of its time: its tuning.md describes the desk path of generator 3. Run again, this config renders
# today's desk path (generator 8: eye 0.8 m from the desk, gaze moving with it; experiments/tuning/desk_path.yaml)
# in desk-7x10, so its figures will differ from the record.
name: kinect_fattening
seed: 1
threads: [2]
allocator: {trim_threshold: 1073741824, mmap_threshold: 33554432}
repeats: 1
success: {max_trans_cm: 5, max_rot_deg: 2}
datasets:
  - {name: fr1_xyz_tune_stride5, data: tum_fr1_xyz, frames: "0:120", stride: 5}
  - name: synthetic_fat0
    synthetic: {scene: desk-7x10, sensor: kinect, trajectory: desk, frames: 120, seed: 1,
                kinect: {distortion: true, rolling_shutter: true, groundtruth_offset_s: -0.03, groundtruth_rate_hz: 100, fattening_px: 0}}
    stride: 5
  - name: synthetic_fat2
    synthetic: {scene: desk-7x10, sensor: kinect, trajectory: desk, frames: 120, seed: 1,
                kinect: {distortion: true, rolling_shutter: true, groundtruth_offset_s: -0.03, groundtruth_rate_hz: 100, fattening_px: 2}}
    stride: 5
  - name: synthetic_fat4
    synthetic: {scene: desk-7x10, sensor: kinect, trajectory: desk, frames: 120, seed: 1,
                kinect: {distortion: true, rolling_shutter: true, groundtruth_offset_s: -0.03, groundtruth_rate_hz: 100, fattening_px: 4}}
    stride: 5
methods:
  - method: sift_projection
  - method: sift_fpfh_icp
  - method: micp
  - method: surf_ndt
  - method: harris_surf_constrained
  - method: open3d_rgbd_odometry
  - method: open3d_icp_point_to_plane
  - method: open3d_colored_icp
  - method: open3d_fgr
  - method: open3d_fpfh_ransac_icp
  - method: pcl_gicp
  - method: pcl_icp_point_to_plane
  - method: pcl_icp_point_to_point
  - method: pcl_ndt
  - method: template_centroid_icp
