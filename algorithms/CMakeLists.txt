# Rank 5 (docs/architecture.md): building blocks shared by every method (rgbd_blocks; rgbd_meshing, its peer).
add_library(rgbd_blocks STATIC
  blocks/features/sift_features.cpp
  blocks/features/surf_hessian.cpp
  blocks/features/surf_descriptor.cpp
  blocks/matching/descriptor_matching.cpp
  blocks/estimate/rigid_transform.cpp
  blocks/estimate/noise_weighted_rigid.cpp
  blocks/robust/ransac.cpp
  blocks/refine/icp_point_to_point.cpp
  blocks/points/pcl_cloud.cpp
  blocks/filters/voxel_grid.cpp
  blocks/features/normals.cpp
  blocks/features/sift3d.cpp
  blocks/features/fpfh.cpp
  blocks/matching/nearest_neighbour.cpp
  blocks/mapping/fuse_map.cpp
  blocks/mapping/plane_fit.cpp
  blocks/mapping/greedy_triangulation.cpp
  blocks/matching/flann_matching.cpp
  blocks/matching/linear_knn.cpp
  blocks/robust/homography_filter.cpp
  blocks/refine/ndt.cpp
  blocks/refine/icp_point_to_plane.cpp
  blocks/refine/gicp.cpp
  blocks/matching/constrained_matching.cpp
  blocks/features/harris.cpp
  blocks/mapping/pose_graph.cpp
  blocks/filters/outlier_removal.cpp
  blocks/filters/mls_smoothing.cpp
  blocks/estimate/trilateration.cpp
  blocks/features/landmark_recognition.cpp
)
target_link_libraries(rgbd_blocks PUBLIC rgbd_metrics)
# PCL only where a block wraps it (one algorithm per translation unit).
target_include_directories(rgbd_blocks PUBLIC ${PCL_INCLUDE_DIRS})
target_compile_definitions(rgbd_blocks PUBLIC ${PCL_DEFINITIONS})
target_link_libraries(rgbd_blocks PRIVATE ${PCL_LIBRARIES})
# PlaneFit and linear_knn_l2 repeat PCL's inlier count and FLANN's L2 distance operation for operation; a build for
# a CPU with FMA must not fuse them.
set_source_files_properties(blocks/mapping/plane_fit.cpp blocks/matching/linear_knn.cpp PROPERTIES COMPILE_OPTIONS
                            -ffp-contract=off)

# Surface meshing. CGAL's templates compile slowly (30-40 s a file), so one reconstruction
# algorithm per translation unit, and CGAL stays private to this library.
add_library(rgbd_meshing STATIC
  blocks/meshing/surface_mesh.cpp
  blocks/meshing/face_orientation.cpp
  blocks/meshing/cloud_io.cpp
  blocks/meshing/oriented_normals.cpp
  blocks/meshing/advancing_front.cpp
  blocks/meshing/scale_space.cpp
  blocks/meshing/poisson.cpp
  blocks/meshing/mesh_stats.cpp
  blocks/meshing/mesh_preview.cpp
  blocks/meshing/mesh_render.cpp
  blocks/meshing/nearest_distance.cpp
  blocks/meshing/tsdf.cpp
)
target_link_libraries(rgbd_meshing PUBLIC rgbd_metrics PRIVATE CGAL::CGAL CGAL::Eigen3_support Open3D::Open3D)

# Rank 6, comparison methods: one file per library; Open3D is linked here only.
add_library(rgbd_baselines STATIC
  baselines/pcl_baselines.cpp
  baselines/open3d_baselines.cpp
)
target_link_libraries(rgbd_baselines PUBLIC rgbd_blocks rgbd_method PRIVATE Open3D::Open3D)

# Rank 7: one folder per paper method; methods.cpp is the registry list (one line per method).
add_library(rgbd_methods STATIC
  sift_projection/sift_projection.cpp
  template/centroid_icp.cpp
  sift_fpfh_icp/sift_fpfh_icp.cpp
  surf_ndt/surf_ndt.cpp
  harris_surf_constrained/harris_surf_constrained.cpp
  micp/micp.cpp
  methods.cpp
)
# Methods link only the blocks and the harness below them, never the runner (tests/layering checks).
target_link_libraries(rgbd_methods PUBLIC rgbd_blocks rgbd_baselines rgbd_registry)
