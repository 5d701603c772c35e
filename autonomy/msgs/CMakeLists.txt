# the boundary structs shared by sim/ and autonomy/: header-only, no simulator or GL types
lander_add_module(msgs DEPS Eigen3::Eigen opencv_core)
