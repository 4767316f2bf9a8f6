# Tuning the synthetic desk's content (harness/synth/mesh_scene.cpp: printed papers, book covers, a key grid,
# a white desk top, a carpet; generator=5) and the Kinect model's optics options (optical_blur_px, bayer) on the
# tune split only (experiments/splits.yaml). Image statistics: `rgbd-bench realism` of synthetic seed 1 (a
# tune seed) against fr1/xyz frames 0-119 for optical_blur_px 0, 0.5, 0.8, 1.1 with and without the Bayer
# mosaic; the rule, fixed before the runs: the smallest mean |log ratio| over the nine keypoint and image
# rows (SIFT / frame, finest-scale fraction, repeat distance, repeat fraction below delta, wrong matches,
# SURF / frame, Harris / frame, mean gradient, flat-region noise). The rankings below, every method of
# experiments/realism.yaml at stride 5 on both, give the two rank correlations of the chosen desk on the
# tune half, beside kinect_fattening's fattening_px 4 row (the desk before the print). The test half
# (realism.yaml: seed 100, frames 120-239) is run only after the choice.
# A record of its time: its tuning.md describes the desk path of generator 5. Run again, this config renders
# today's desk path (generator 8: eye 0.8 m from the desk, gaze moving with it; experiments/tuning/desk_path.yaml)
# in desk-7x10, so its figures will differ from the record.
name: kinect_desk_print
seed: 1
threads: [2]
allocator: {trim_threshold: 1073741824, mmap_threshold: 33554432}
repeats: 1
success: {max_trans_cm: 5, max_rot_deg: 2}
datasets:
  - {name: fr1_xyz_tune_stride5, data: tum_fr1_xyz, frames: "0:120", stride: 5}
  - name: synthetic_print
    synthetic: {scene: desk-7x10, sensor: kinect, trajectory: desk, frames: 120, seed: 1,
                kinect: {distortion: true, rolling_shutter: true, groundtruth_offset_s: -0.03, groundtruth_rate_hz: 100}}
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
