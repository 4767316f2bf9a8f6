# Layer 3: building blocks shared by every method.
add_library(rgbd_blocks STATIC
  blocks/features/sift_features.cpp
  blocks/matching/descriptor_matching.cpp
  blocks/estimate/rigid_transform.cpp
  blocks/robust/ransac.cpp
)
target_link_libraries(rgbd_blocks PUBLIC rgbd_harness)

# Layer 4: one folder per paper method; methods.cpp is the registry list (one line per method).
add_library(rgbd_methods STATIC
  sift_projection/sift_projection.cpp
  methods.cpp
)
target_link_libraries(rgbd_methods PUBLIC rgbd_blocks rgbd_runner)
