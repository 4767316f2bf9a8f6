# Rank 8 (apps/: uses the harness and the methods): analyses of results folders that need the building
# blocks (planes, clouds, CGAL meshes) or the methods: room width, cloud error, time offset, meshes of
# results, landmark localisation, realism, and the map-fusion cell step the command line registers.
add_library(rgbd_analysis STATIC
  map_fusion.cpp
  room_width.cpp
  cloud_error.cpp
  time_offset.cpp
  mesh_results.cpp
  mesh_review_settings.cpp
  mesh_truth.cpp
  visible_surface.cpp
  mesh_scoring.cpp
  mesh_pictures.cpp
  mesh_jobs.cpp
  mesh_index.cpp
  landmark_localisation.cpp
  realism.cpp
  realism_ranking.cpp
  realism_agreement.cpp
  realism_floors.cpp
  realism_motion.cpp
)
target_link_libraries(rgbd_analysis PUBLIC rgbd_runner rgbd_report rgbd_methods rgbd_meshing)
rgbd_unity(rgbd_analysis 5)
