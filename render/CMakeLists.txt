# off-screen rendering of the model's cameras (osmesa), the vehicle's stereo rig and its depth
# modes. links osmesa only: a binary that also loads libEGL breaks mujoco's gl loader (DESIGN.md)
lander_add_module(render
  SOURCES
    camera_renderer.cc
    depth_buffer.cc
    depth_clip.cc
    depth_image_io.cc
    depth_mode.cc
    depth_noise.cc
    frustum_cull.cc
    image_noise.cc
    osmesa_context.cc
    render_options.cc
    stereo_matcher.cc
    stereo_rig.cc
    subpixel_refiner.cc
  DEPS lander::core lander::sim lander::msgs mujoco::mujoco PkgConfig::OSMesa Eigen3::Eigen
       opencv_core opencv_imgproc opencv_imgcodecs opencv_calib3d)
