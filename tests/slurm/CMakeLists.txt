# lander mc submit on a real one-node Slurm cluster (label slurm): one_node_cluster.sh starts
# munged, slurmctld and slurmd in a temporary directory, runs the test binary against them and
# stops them again. one ctest entry for the binary, so the cluster starts once
add_executable(slurm_cluster_test slurm_cluster_test.cc)
target_link_libraries(slurm_cluster_test PRIVATE lander::montecarlo lander::test_support
  GTest::gtest GTest::gtest_main)
target_compile_options(slurm_cluster_test PRIVATE ${LANDER_WARNINGS})
target_compile_definitions(slurm_cluster_test PRIVATE
  LANDER_BIN="$<TARGET_FILE:lander>"
  TINY_SCENARIO="${PROJECT_SOURCE_DIR}/tests/montecarlo/tiny.yaml"
  TINY_TIMEOUT_S="150")
add_dependencies(slurm_cluster_test lander)

# the script ends the test (and its daemons) itself before ctest's TIMEOUT would kill it outright
add_test(NAME slurm_cluster
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/one_node_cluster.sh --time-limit 1500
    $<TARGET_FILE:slurm_cluster_test>)
set_tests_properties(slurm_cluster PROPERTIES LABELS slurm TIMEOUT 1620)
