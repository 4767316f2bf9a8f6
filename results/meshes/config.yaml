# Meshes a reviewer can judge (issues 10, 53): every paper method and two baselines fuse their map of a
# synthetic room (its true surface known) and of TUM fr1/xyz (a real recording); `rgbd-bench mesh` then
# meshes each map with CGAL and with Open3D's TSDF, judges every mesh against a reference built from the
# same frames placed with the true poses (and against every frame, and on the synthetic room against the true
# surface the cameras saw), and draws contact sheets with shared cameras and a top-down slice.
#   ./build/rgbd-bench run experiments/meshes.yaml --output results/meshes
#   xvfb-run -a -s "-screen 0 1280x1024x24" ./build/rgbd-bench mesh results/meshes \
#       --algorithm advancing_front --algorithm scale_space --algorithm poisson
name: meshes
seed: 1
threads: 2
allocator: {trim_threshold: 1073741824, mmap_threshold: 33554432}
success: {max_trans_cm: 5, max_rot_deg: 2}
map:
  # Paper 000 sec. G: a frame joins the map when it moved 10 cm; 2 cm voxels (paper 000, paper 002 sec. 2.1).
  min_translation: 0.10
  voxel: 0.02
  # The TSDF baseline with Open3D's reconstruction system's settings (examples/python/reconstruction_system:
  # integrate_scene.py's voxel tsdf_cubic_size / 512 = 3.0 / 512 m and sdf_trunc 0.04 m; initialize_config.py's
  # max_depth 3.0 m), integrated from the same frames and poses as each map.
  tsdf: {voxel: 0.005859375, sdf_trunc: 0.04, max_depth: 3.0}
  # Declared before any run: 2 x 10^4 samples per m2 (3.5 mm mean spacing, well under the 1 cm threshold),
  # 0.5 m bootstrap blocks (large against the 2 cm voxel and the 5 cm threshold, about 100 per scene), the
  # advancing front on the contact sheets (the project's default mesher), a 5 cm colour scale (the largest tau).
  review:
    sheet_mesher: advancing_front
    samples_per_m2: 20000
    block_m: 0.5
    resamples: 1000
    heatmap_max_cm: 5
    poisson_repeats: 2
    up: [0, 0, 1]
    slice_m: {synthetic_room: 1.5, fr1_xyz: 1.0}
    panel: [256, 192]  # pixels per view: the committed sheets stay near 2 MB together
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
profiles:
  # A quick look while developing: two methods on the synthetic room.
  quick: {datasets: [synthetic_room], methods: [sift_projection_rigid_ransac, sift_fpfh_icp]}
