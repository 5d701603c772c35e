# the order of the house, read from the source tree: includes and links (docs/architecture.md)
lander_add_test(layering_test LABEL boundary
  SOURCES layering_test.cc
  DEPS)
target_compile_definitions(layering_test PRIVATE LANDER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
