# The CI regression gate's suite: the paper methods recorded so far on a synthetic sequence and a slice of
# TUM fr1/xyz, serial and on 2 threads in one process. Expectations: results/baseline/ci.yaml, checked by
# `rgbd-bench check` (scripts/test.sh runs it after the unit tests). Sized for <= 5 minutes on 2 cores.
name: ci
seed: 1
threads: [1, 2]
# glibc malloc: keep freed memory instead of returning it to the kernel after every large frame buffer
# (mmap threshold at its 32 MiB maximum, trim at 1 GiB). Measured here: without it the serial run paid
# ~40% more time in page faults than the parallel one that follows it, inflating "speedup" to 2.4x.
allocator: {trim_threshold: 1073741824, mmap_threshold: 33554432}
repeats: 3   # speedup = median serial / median 2-thread wall time over the repeats
success: {max_trans_cm: 5, max_rot_deg: 2}
datasets:
  # Through the Kinect model (quantised, partly missing depth, exposure and shot noise), so the
  # gate also guards the sensor model the other synthetic experiments use; the analytic renderer before.
  - name: synthetic_room
    synthetic: {scene: room-4x5, sensor: kinect, trajectory: handheld, frames: 30, seed: 21}
  - name: fr1_xyz_0_45
    data: tum_fr1_xyz
    frames: "0:45"
methods:
  - method: sift_projection
  - method: sift_projection
    label: sift_projection_rigid_ransac
    params: {estimator: rigid, ransac: true}
  - method: sift_fpfh_icp
  - method: surf_ndt
  - method: template_centroid_icp
