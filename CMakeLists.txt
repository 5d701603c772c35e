cmake_minimum_required(VERSION 3.25)
project(lander LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(LanderModule)

# every dependency is a Debian 12 package installed by tools/setup.sh
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs calib3d features2d)
find_package(mujoco REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMesa REQUIRED IMPORTED_TARGET osmesa)
find_package(octomap REQUIRED)
find_package(Open3D REQUIRED)
find_package(OpenMP REQUIRED)  # gcc's libgomp: caps open3d's threads
find_package(ompl REQUIRED)
find_package(NLopt REQUIRED)
find_package(assimp REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nanoflann REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(tinyxml2 REQUIRED)  # JUnit XML of lander mc
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)

enable_testing()
include(GoogleTest)

# the order of the house (docs/architecture.md): each layer includes and links only those above it here
add_subdirectory(core)
add_subdirectory(autonomy)
add_subdirectory(sim)
add_subdirectory(worlds)
add_subdirectory(render)
add_subdirectory(app)
add_subdirectory(tests)
