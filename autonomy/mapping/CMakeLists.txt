# mapping: the planning OctoMap (0.5 m) and the operator's mesh
lander_add_module(mapping
  SOURCES
    occupancy_map.cc
  DEPS lander::core lander::msgs Eigen3::Eigen opencv_core ${OCTOMAP_LIBRARIES})
target_include_directories(lander_mapping SYSTEM PUBLIC ${OCTOMAP_INCLUDE_DIRS})
