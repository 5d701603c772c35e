lander_add_test(scenario_tests LABEL scenario
  SOURCES diagnostics_test.cc loader_test.cc randomize_test.cc fuzz_corpus_test.cc target_test.cc
  DEPS lander::scenario)
target_compile_definitions(scenario_tests PRIVATE LANDER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# `lander validate` itself: exit 2 and FILE:LINE:COLUMN on a broken file, exit 0 on a good one
add_test(NAME scenario.validate_cli
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/validate_cli_test.sh $<TARGET_FILE:lander>
          ${PROJECT_SOURCE_DIR})
set_tests_properties(scenario.validate_cli PROPERTIES LABELS scenario)

# the libFuzzer target: clang only, e.g.
#   cmake -B build-fuzz -DLANDER_FUZZ=ON -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang
#   ninja -C build-fuzz scenario_fuzz
#   build-fuzz/tests/scenario/scenario_fuzz tests/scenario/fuzz_corpus -max_total_time=300
option(LANDER_FUZZ "build the libFuzzer target of the scenario loader (clang only)" OFF)
if(LANDER_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "LANDER_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # coverage-guided on the loader itself; the option structs' Validate() come uninstrumented
  target_compile_options(lander_scenario PRIVATE -fsanitize=fuzzer-no-link,address,undefined
                         -fno-omit-frame-pointer -g)
  add_executable(scenario_fuzz fuzz_loader.cc)
  target_link_libraries(scenario_fuzz PRIVATE lander::scenario)
  target_compile_options(scenario_fuzz PRIVATE ${LANDER_WARNINGS} -fsanitize=fuzzer,address,undefined -g)
  target_link_options(scenario_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
endif()
