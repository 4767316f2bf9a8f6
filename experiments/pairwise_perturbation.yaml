# Pairwise perturbation benchmark (libpointmatcher / Pomerleau et al. 2013 style):
# `rgbd-bench pairwise experiments/pairwise_perturbation.yaml`. 12 fixed frame pairs per dataset drawn
# with the seed, each method started from the ground-truth pose perturbed by each magnitude in 2 random
# directions; per method the distribution of the final errors and its 50/75/95% quantiles
# (pairwise.md; cumulative distributions: scripts/plot_pairwise.py). ~10 minutes on 2 cores.
name: pairwise_perturbation
seed: 7
threads: [2]
allocator: {trim_threshold: 1073741824, mmap_threshold: 33554432}
success: {max_trans_cm: 5, max_rot_deg: 2}
pairwise:
  pairs: 12
  gap: 5          # source = target + 5 frames (paper 000's stride)
  draws: 2
  magnitudes:
    - {trans_m: 0.00, rot_deg: 0}
    - {trans_m: 0.05, rot_deg: 2}
    - {trans_m: 0.10, rot_deg: 5}
    - {trans_m: 0.20, rot_deg: 10}
datasets:
  - {name: fr1_xyz, data: tum_fr1_xyz}
  - name: synthetic_handheld
    synthetic: {scene: room-4x5, trajectory: handheld, frames: 60, seed: 21}
methods:
  - method: sift_projection
  - method: surf_ndt
  - method: harris_surf_constrained
  - method: open3d_icp_point_to_plane
  - method: open3d_colored_icp
  - method: open3d_fpfh_ransac_icp
  - method: open3d_fgr
  - method: open3d_rgbd_odometry
  - method: pcl_icp_point_to_point
  - method: pcl_icp_point_to_plane
  - method: pcl_gicp
  - method: pcl_ndt
