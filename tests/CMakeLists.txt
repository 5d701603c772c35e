# lander_bench first: each module's tests folder adds its benchmarks to it
add_subdirectory(bench)
add_subdirectory(sim)
add_subdirectory(perception)
add_subdirectory(control)
add_subdirectory(estimation)
add_subdirectory(mapping)
add_subdirectory(planning)
add_subdirectory(render)
add_subdirectory(worlds)

add_test(NAME autonomy.no_simulator_includes
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/autonomy_boundary_test.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(autonomy.no_simulator_includes PROPERTIES LABELS boundary)
