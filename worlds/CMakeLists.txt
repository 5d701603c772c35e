# procedural rubble worlds, mesh import (assimp), ground-truth height and landing-safety maps
lander_add_module(worlds
  SOURCES
    buildings.cc
    clutter.cc
    convex_pieces.cc
    debris.cc
    generator.cc
    ground.cc
    ground_truth.cc
    ground_truth_io.cc
    heaps.cc
    height_map.cc
    imported_mesh.cc
    layout.cc
    mesh_import.cc
    pieces.cc
    polytope.cc
    safety_map.cc
    scene.cc
    scene_mjcf.cc
    solid.cc
    spec_overrides.cc
    static_bodies.cc
    structure.cc
    textures.cc
    world_document.cc
    world_spec.cc
  DEPS lander::core lander::sim mujoco::mujoco Eigen3::Eigen nlohmann_json::nlohmann_json assimp::assimp
       opencv_core opencv_imgproc opencv_imgcodecs)
