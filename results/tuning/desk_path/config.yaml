# Tuning the desk path's gaze and stance (harness/synth/camera_paths.cpp, "desk"; generators 7 and 8) on the tune split only
# (experiments/splits.yaml): fr1/xyz frames 0-119 and synthetic seeds 1-4. The path had held its gaze on the
# desk, so the desk moved 11.7 px per stride-5 pair in the image where on fr1/xyz's tune half it moves 26.0 px.
# The grid (follow 0.8 / 1 / 1.2 x sway 1 / 1.4, then 1.2 x 1.1 and 1.1 x 1.2) and its rule, fixed before it
# ran: the smallest |log(motion / 26.0 px)| + |log(rotation / 2.40 deg)|, medians per stride-5 pair, mean
# over seeds 1-4 (results/tuning/desk_path/tuning.md). Generator 8 then moved the eye from 1 m to 0.8 m in
# front of the desk and the room's far wall to 2.2 m behind it (desk-7x6.5), by a second rule fixed before
# its grid: the largest histogram intersection of the valid depth with fr1/xyz's tune half (0.5 m bins);
# then re-ran the first grid's rule over follow 1 / 1.1 / 1.2 x sway 0.8 / 0.9 / 1. These runs rank every method of
# experiments/realism.yaml on seed 1 and on the tune half, for the tune-half rank correlations of the chosen
# path; the test half (experiments/realism.yaml: seed 100, frames 120-239) ran only after the choice.
# Run: build/rgbd-bench run experiments/tuning/desk_path.yaml --output results/tuning/desk_path --force
# then: build/rgbd-bench realism results/tuning/desk_path/data/scene_desk*seed_1_*generator_9
#   ../shared/datasets/tum_fr1_xyz --real-frames 0:120 --runs results/tuning/desk_path
#   --synthetic-name synthetic_desk_path --real-name fr1_xyz_tune_stride5 --output results/tuning/desk_path
name: desk_path
seed: 1
threads: [2]
allocator: {trim_threshold: 1073741824, mmap_threshold: 33554432}
repeats: 1
success: {max_trans_cm: 5, max_rot_deg: 2}
datasets:
  - {name: fr1_xyz_tune_stride5, data: tum_fr1_xyz, frames: "0:120", stride: 5}
  - name: synthetic_desk_path
    synthetic: {scene: desk-7x6.5, sensor: kinect, trajectory: desk, frames: 120, seed: 1,
                kinect: {distortion: true, rolling_shutter: true, groundtruth_offset_s: -0.03, groundtruth_rate_hz: 100}}
    stride: 5
methods:
  - method: sift_projection
  - method: sift_fpfh_icp
  # fr1/xyz ships no landmark library, so micp runs landmark-free there; on the synthetic sequence it would
  # find the posters' landmarks.txt and trilaterate with paper 001's robot model (the Kinect 50 cm above the
  # floor), which a hand-held camera 1.5 m up breaks: on the tune half (results/tuning/kinect_desk_print) its
  # trajectory jumped 0.5 m at frame 5, ATE 24.8 cm. Landmark-free on both, it sees what the others see.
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
