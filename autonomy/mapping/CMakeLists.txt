# mapping: the planning OctoMap (0.5 m), the fine top surface the descent is checked on (0.1 m) and the operator's mesh (open3d's TSDF, written by assimp).
# open3d is linked privately: its headers stay in tsdf_map.cc. it loads libGL/libGLX (glvnd) but
# not libEGL, so osmesa rendering in the same binary keeps working (DESIGN.md; tsdf_map.h)
lander_add_module(mapping
  SOURCES
    mesh_writer.cc
    occupancy_map.cc
    surface_map.cc
    tsdf_map.cc
  DEPS lander::core lander::msgs Eigen3::Eigen opencv_core ${OCTOMAP_LIBRARIES} assimp::assimp)
target_include_directories(lander_mapping SYSTEM PUBLIC ${OCTOMAP_INCLUDE_DIRS})
target_link_libraries(lander_mapping PRIVATE Open3D::Open3D OpenMP::OpenMP_CXX)
