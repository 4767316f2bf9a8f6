# The main job (README, scripts/main_job.sh): the embedded default, no download. Every paper method in
# its published form and the strongest library baselines, on the same frames of the default synthetic
# hand-held sequence (`rgbd-bench generate`'s defaults: a walk around an office desk in a furnished 7 m x
# 10 m room, paper 002's Table 1 room size, with fr1/desk's speeds and viewing distance) rendered by the
# ray-traced Kinect v1 model (missing depth, disparity steps, colour/depth stamps 12 ms apart,
# motion blur), at 1 and 2 threads: the serial baseline and the parallel run, same process, same
# allocator settings.
#
# Sized for a few minutes after the build on 2 cores (README, "The main job" has the measured time; on
# this sequence the run takes 55 s): 12 frames (every 2nd of the first 24, 0.8 s of motion). The per-pair
# costs differ by 200x (pcl_gicp ~1.2 s a pair serially, harris_surf_constrained ~5 ms), so the slowest
# methods set the length. Twelve
# frames give wide intervals: this run shows the harness and the methods side by side; the comparison
# with real data and enough frames is experiments/compare_tum.yaml.
name: default
seed: 1
threads: [1, 2]
# glibc malloc: keep freed memory instead of returning it to the kernel after every large frame buffer
# (mmap threshold at its 32 MiB maximum, trim at 1 GiB). Measured here: without it the serial run paid
# ~40% more time in page faults than the parallel one that follows it, inflating "speedup" to 2.4x.
allocator: {trim_threshold: 1073741824, mmap_threshold: 33554432}
repeats: 1
success: {max_trans_cm: 5, max_rot_deg: 2}
datasets:
  - name: synthetic_handheld
    synthetic: {scene: desk-7x10, sensor: kinect, trajectory: scan, frames: 24, seed: 1}
    stride: 2
methods:
  # The five papers, as published.
  - method: sift_projection              # paper 002: SIFT matches, 12-unknown least squares (eq 12)
  - method: sift_fpfh_icp                # paper 000: 3D SIFT + FPFH, RANSAC, ICP
  - method: micp                         # paper 001: filter chain, landmarks, ICP against the map with the gate
  - method: surf_ndt                     # paper 003: SURF, homography filter, least squares, NDT
  - method: harris_surf_constrained      # paper 004: Harris + SURF, locality / depth constraints, RANSAC, graph
  # The strongest library baselines, run through the same harness.
  - method: open3d_rgbd_odometry
  - method: open3d_icp_point_to_plane
  - method: pcl_gicp
profiles:
  # The main job's test (CTest main_job.quick): every method, 4 frames, both thread counts.
  quick: {max_frames: 4}
