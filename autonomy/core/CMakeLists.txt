# small header-only pieces every module shares: option validation messages
lander_add_module(core DEPS Eigen3::Eigen)
