# a stand-in for `lander run` for the unit tests: result.json from the seed, or a crash, a hang or
# a rejected input on listed seeds
add_executable(mc_fake_episode fake_episode.cc)
target_link_libraries(mc_fake_episode PRIVATE nlohmann_json::nlohmann_json)
target_compile_options(mc_fake_episode PRIVATE ${LANDER_WARNINGS})

lander_add_test(montecarlo_test LABEL montecarlo
  SOURCES
    batch_options_test.cc
    batch_stop_test.cc
    batch_test.cc
    checks_test.cc
    gate_test.cc
    slurm_submit_test.cc
    statistics_test.cc
  DEPS lander::montecarlo lander::test_support)
target_compile_definitions(montecarlo_test PRIVATE FAKE_EPISODE="$<TARGET_FILE:mc_fake_episode>"
  JUNIT_XSD="${CMAKE_CURRENT_SOURCE_DIR}/junit.xsd")
add_dependencies(montecarlo_test mc_fake_episode)

# the same with the real `lander run` on a tiny scenario of our own
lander_add_test(montecarlo_acceptance_test LABEL montecarlo
  SOURCES mc_acceptance_test.cc
  DEPS lander::montecarlo lander::test_support opencv_imgcodecs opencv_imgproc)
target_compile_definitions(montecarlo_acceptance_test PRIVATE
  LANDER_BIN="$<TARGET_FILE:lander>"
  TINY_SCENARIO="${CMAKE_CURRENT_SOURCE_DIR}/tiny.yaml"
  TINY_TIMEOUT_S="150")
add_dependencies(montecarlo_acceptance_test lander)

# the CI recipe of docs/montecarlo.md, its commands run as written on the tiny scenario
lander_add_test(montecarlo_ci_recipe_test LABEL montecarlo
  SOURCES ci_recipe_test.cc
  DEPS lander::montecarlo lander::test_support yaml-cpp)
target_compile_definitions(montecarlo_ci_recipe_test PRIVATE
  LANDER_BIN="$<TARGET_FILE:lander>"
  TINY_SCENARIO="${CMAKE_CURRENT_SOURCE_DIR}/tiny.yaml"
  MONTECARLO_DOC="${PROJECT_SOURCE_DIR}/docs/montecarlo.md"
  JUNIT_XSD="${CMAKE_CURRENT_SOURCE_DIR}/junit.xsd")
add_dependencies(montecarlo_ci_recipe_test lander)
