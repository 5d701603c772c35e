# the estimator in the simulator: rendered stereo over rubble worlds, flown by the demo pilot
lander_add_test(estimation_sim_test LABEL estimation
  SOURCES
    survey_flight.cc
    survey_test.cc
  DEPS lander::estimation lander::sim lander::fly lander::render lander::worlds)

lander_add_test(estimation_rendered_vo_test LABEL estimation
  SOURCES rendered_vo_test.cc
  DEPS lander::estimation lander_render_test_scenes)
