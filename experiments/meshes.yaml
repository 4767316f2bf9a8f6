# Meshes for qualitative review: every paper method and two baselines fuse their map of a
# synthetic room (exact surface known) and of TUM fr1/xyz; `rgbd-bench mesh results/meshes` then meshes
# each map with CGAL and puts them side by side (a poorer registration shows as doubled walls).
#   ./build/rgbd-bench run experiments/meshes.yaml --output results/meshes
#   xvfb-run -a ./build/rgbd-bench mesh results/meshes --algorithm advancing_front --algorithm scale_space --algorithm poisson
name: meshes
seed: 1
threads: 2
allocator: {trim_threshold: 1073741824, mmap_threshold: 33554432}
success: {max_trans_cm: 5, max_rot_deg: 2}
# Paper 000 sec. G: a frame joins the map when it moved 10 cm; 2 cm voxels (paper 000, paper 002 sec. 2.1).
map: {min_translation: 0.10, voxel: 0.02}
datasets:
  - name: synthetic_room
    synthetic: {scene: room-4x5, trajectory: handheld, frames: 60, seed: 21}
  - name: fr1_xyz
    data: tum_fr1_xyz
methods:
  - method: sift_projection
    label: sift_projection_rigid_ransac
    params: {estimator: rigid, ransac: true}
  - method: sift_fpfh_icp
  - method: surf_ndt
  - method: harris_surf_constrained
  - method: template_centroid_icp
  - method: open3d_icp_point_to_plane
  - method: pcl_gicp
