# The Kinect model's depth noise on the tune split only (experiments/splits.yaml): fr1/xyz frames 0-119 against
# synthetic seed 1 (generator=6). Two corrections to the noise model, both taken from Nguyen et al. 2012 rather
# than from these numbers: their sigma_z is the quantised output's scatter, so the quantisation's variance
# (step^2 / 12) comes out of it; and their axial noise is flat over 10-60 deg, so the lateral jitter moves depth
# edges and no longer scatters the depth inside a surface (harness/synth/kinect_model.hpp). The `realism`
# noise row now measures the depth residual along the ray (tilt-free); results/tuning/kinect_depth_noise/
# tuning.md gives the curves before and after. The rankings of every method of experiments/realism.yaml at
# stride 5 on both give the two rank correlations on the tune half; the test half (realism.yaml) is run after.
# A record of its time: its tuning.md describes the desk path of generator 6. Run again, this config renders
# today's desk path (generator 8: eye 0.8 m from the desk, gaze moving with it; experiments/tuning/desk_path.yaml)
# in desk-7x10, so its figures will differ from the record.
name: kinect_depth_noise
seed: 1
threads: [2]
allocator: {trim_threshold: 1073741824, mmap_threshold: 33554432}
repeats: 1
success: {max_trans_cm: 5, max_rot_deg: 2}
datasets:
  - {name: fr1_xyz_tune_stride5, data: tum_fr1_xyz, frames: "0:120", stride: 5}
  - name: synthetic_depth_noise
    synthetic: {scene: desk-7x10, sensor: kinect, trajectory: desk, frames: 120, seed: 1,
                kinect: {distortion: true, rolling_shutter: true, groundtruth_offset_s: -0.03, groundtruth_rate_hz: 100}}
    stride: 5
methods:
  - method: sift_projection
  - method: sift_fpfh_icp
  - {method: micp, params: {landmarks: "off"}}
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
