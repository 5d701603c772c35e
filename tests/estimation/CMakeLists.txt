lander_add_test(estimation_test LABEL estimation
  SOURCES
    eskf_test.cc
  DEPS lander::estimation lander::sim_sensors)
