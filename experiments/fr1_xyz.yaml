# sift_projection (paper 002) on the real TUM fr1/xyz frames in ../shared/datasets (or $RGBD_BENCH_DATA):
# every frame, and every 5th frame (paper 000's stride), both estimators, serial and 2 threads.
name: fr1_xyz
seed: 1
threads: [1, 2]
# glibc malloc: keep freed memory instead of returning it to the kernel after every large frame buffer
# (mmap threshold at its 32 MiB maximum, trim at 1 GiB). Measured here: without it the serial run paid
# ~40% more time in page faults than the parallel one that follows it, inflating "speedup" to 2.4x.
allocator: {trim_threshold: 1073741824, mmap_threshold: 33554432}
datasets:
  - name: fr1_xyz
    data: tum_fr1_xyz
  - name: fr1_xyz_stride5
    data: tum_fr1_xyz
    stride: 5
methods:
  - method: sift_projection
  - method: sift_projection
    label: sift_projection_rigid
    params: {estimator: rigid}
  - method: sift_projection
    label: sift_projection_rigid_ransac  # not in the paper: RANSAC outlier rejection before the rigid estimate
    params: {estimator: rigid, ransac: true}
