lander_add_test(mapping_test LABEL mapping
  SOURCES
    occupancy_map_test.cc
  DEPS lander::mapping)
