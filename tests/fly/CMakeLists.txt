lander_add_test(fly_test LABEL sim
  SOURCES
    fly_demo_test.cc
  DEPS lander::fly)
