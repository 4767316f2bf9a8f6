# The main comparison: every registered method, paper methods and library baselines alike, on
# the same frames, timed the same way in one process. `rgbd-bench run experiments/compare_tum.yaml`;
# report.md opens with one summary table per dataset (methods as rows, best value per column in bold).
# Takes about 45 minutes on 2 cores.
name: compare_tum
seed: 1
threads: [1, 2]   # frames per second at 1 and 2 threads
repeats: 1
# The same glibc malloc settings for every method (recorded in meta.json): Open3D's odometry time moved
# 1.3-1.5x with these thresholds alone.
allocator: {trim_threshold: 1073741824, mmap_threshold: 33554432}
success: {max_trans_cm: 5, max_rot_deg: 2}
datasets:
  - {name: fr1_xyz, data: tum_fr1_xyz}
  - {name: fr1_xyz_stride5, data: tum_fr1_xyz, stride: 5}
  - {name: fr3_cabinet_keyframes, data: tum_fr3_cabinet_keyframes}
  - {name: fr1_desk_9frames, data: tum_fr1_desk_9frames}
  - {name: redwood_5frames, data: open3d_test_data_v0.15.1/RGBD}
  - name: synthetic_handheld
    synthetic: {scene: room-4x5, trajectory: handheld, frames: 60, seed: 21}
  - name: synthetic_robot
    synthetic: {scene: room-6x8, trajectory: robot, frames: 60, seed: 22}
  # The tuning protocol's pairs (experiments/splits.yaml): the same kind of data on both splits, so that
  # report.md's "Tune split vs test split" table shows each method's generalisation gap. Profile `splits`.
  - {name: fr1_xyz_tune_stride5, data: tum_fr1_xyz, frames: "0:120", stride: 5}
  - {name: fr1_xyz_test_stride5, data: tum_fr1_xyz, frames: "120:240", stride: 5}
  - name: synthetic_tune_handheld
    synthetic: {scene: room-7x10, trajectory: handheld, frames: 60, seed: 2}
  - name: synthetic_test_handheld
    synthetic: {scene: room-6x8, trajectory: handheld, frames: 60, seed: 100}
methods:
  # paper methods
  - method: sift_fpfh_icp            # paper 000
  - method: sift_projection          # paper 002
  - method: surf_ndt                 # paper 003
  - method: harris_surf_constrained  # paper 004
  - method: micp                     # paper 001 (landmark-free where a dataset has no landmarks.txt)
  - method: template_centroid_icp    # the template method
  # Open3D 0.16 baselines (tutorial parameters)
  - method: open3d_rgbd_odometry
    label: open3d_rgbd_odometry_hybrid
  - method: open3d_rgbd_odometry
    label: open3d_rgbd_odometry_color
    params: {jacobian: color}
  - method: open3d_icp_point_to_plane
  - method: open3d_colored_icp
  - method: open3d_fpfh_ransac_icp
  - method: open3d_fgr
  # PCL 1.13 baselines
  - method: pcl_icp_point_to_point
  - method: pcl_icp_point_to_plane
  - method: pcl_gicp
  - method: pcl_ndt
    label: pcl_ndt_identity
  - method: pcl_ndt
    label: pcl_ndt_constant_velocity
    params: {prior: constant_velocity}
profiles:
  # scripts/reproduce.py: the share of this comparison it runs (every method, parallel only, the shorter
  # datasets); the full run is both thread counts on every dataset.
  reproduce: {threads: [2], datasets: [fr1_xyz_stride5, fr1_desk_9frames, redwood_5frames]}
  quick: {threads: [2], datasets: [fr1_desk_9frames, redwood_5frames]}
  # Tune vs test split, every method (the tune/test table of the fair-inputs work): the fr1/xyz halves, about 9 minutes on 2
  # cores; the synthetic pair separately (its 60-frame sequences take about 30 minutes for every method).
  splits: {threads: [2], datasets: [fr1_xyz_tune_stride5, fr1_xyz_test_stride5]}
  splits_synthetic: {threads: [2], datasets: [synthetic_tune_handheld, synthetic_test_handheld]}
