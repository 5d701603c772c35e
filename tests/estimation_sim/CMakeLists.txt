# the estimator in the simulator: rendered stereo over rubble worlds, flown by the demo pilot
lander_add_test(estimation_sim_test LABEL estimation
  SOURCES survey_test.cc
  DEPS lander::estimation lander::mission lander::test_support)

lander_add_test(estimation_rendered_vo_test LABEL estimation
  SOURCES rendered_vo_test.cc
  DEPS lander::estimation lander_render_test_scenes)
