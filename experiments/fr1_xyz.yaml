# sift_projection (paper 002) on the real TUM fr1/xyz frames in ../shared/datasets (or $RGBD_BENCH_DATA):
# every frame, and every 5th frame (paper 000's stride), both estimators, serial and 2 threads.
name: fr1_xyz
seed: 1
threads: [1, 2]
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
