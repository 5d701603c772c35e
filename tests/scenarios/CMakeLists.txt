# scoring on analytic ground truth, and whole scenarios flown headless by `lander run`
lander_add_test(run_test LABEL scenario
  SOURCES
    grader_world_test.cc
    landing_score_test.cc
  DEPS lander::run)
target_compile_definitions(run_test PRIVATE LANDER_SCENARIOS_DIR="${PROJECT_SOURCE_DIR}/scenarios")

# one ctest entry per scenario (each flies minutes of sim time; run them alone: ctest -L scenario)
add_executable(scenario_flight_test scenario_flight_test.cc)
target_link_libraries(scenario_flight_test PRIVATE lander::run GTest::gtest GTest::gtest_main)
target_compile_options(scenario_flight_test PRIVATE ${LANDER_WARNINGS})
target_compile_definitions(scenario_flight_test PRIVATE
  LANDER_SCENARIOS_DIR="${PROJECT_SOURCE_DIR}/scenarios")
foreach(flight CollapsedBlockPlannedLanding CollapsedBlockRealStereoLanding
        LowBatteryLandsAtTheCheapestSite CommsLossLandsNearTheStation)
  add_test(NAME scenario.${flight}
    COMMAND scenario_flight_test --gtest_filter=ScenarioFlight.${flight})
  set_tests_properties(scenario.${flight} PROPERTIES LABELS scenario TIMEOUT 1800)
endforeach()

add_test(NAME scenario.run_rejects_bad_input
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_cli_test.sh $<TARGET_FILE:lander>
          ${PROJECT_SOURCE_DIR}/scenarios)
set_tests_properties(scenario.run_rejects_bad_input PROPERTIES LABELS scenario)

# a short flight twice with the same seed (the survey, detection and mapping running)
add_test(NAME scenario.run_is_deterministic
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_determinism_test.sh $<TARGET_FILE:lander>
          ${PROJECT_SOURCE_DIR}/scenarios/collapsed_block_sim.yaml --set success.time_limit=15
          --set world.size_x=30 --set world.size_y=30 --set world.ground_cell=0.2
          --set depth.render.shadows=false)
set_tests_properties(scenario.run_is_deterministic PROPERTIES LABELS scenario TIMEOUT 900)

# the episode page (report.html) of a short flight, rendered in headless Chromium; the screenshot
# stays in the build tree: build/tests/scenarios/episode_page/report.png
add_test(NAME scenario.episode_page_in_chromium
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/episode_page_test.sh $<TARGET_FILE:lander>
          ${PROJECT_SOURCE_DIR}/tests/montecarlo/tiny.yaml ${PROJECT_SOURCE_DIR}/tests/browser
          ${CMAKE_CURRENT_BINARY_DIR}/episode_page 2)
set_tests_properties(scenario.episode_page_in_chromium PROPERTIES LABELS scenario TIMEOUT 600)
