# Helpers that give every module and test the same shape.

# warnings for our own code only (never for third-party headers, which come in as SYSTEM)
set(LANDER_WARNINGS -Wall -Wextra -Werror)

# lander_add_module(NAME SOURCES a.cc ... DEPS target ...)
# creates lander::NAME; a module without sources is header-only (INTERFACE).
# headers are included by their path from the repository root: "sim/vehicle_options.h".
function(lander_add_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  set(target lander_${name})
  if(ARG_SOURCES)
    add_library(${target} STATIC ${ARG_SOURCES})
    target_include_directories(${target} PUBLIC ${PROJECT_SOURCE_DIR})
    target_link_libraries(${target} PUBLIC ${ARG_DEPS})
    target_compile_options(${target} PRIVATE ${LANDER_WARNINGS})
  else()
    add_library(${target} INTERFACE)
    target_include_directories(${target} INTERFACE ${PROJECT_SOURCE_DIR})
    target_link_libraries(${target} INTERFACE ${ARG_DEPS})
  endif()
  add_library(lander::${name} ALIAS ${target})
endfunction()

# lander_add_test(NAME LABEL label SOURCES a_test.cc ... DEPS target ...)
# one GoogleTest binary; each test case becomes a ctest entry carrying LABEL. ::testing::TempDir()
# is a folder of this build tree, so two build trees on one machine never share test files
set(LANDER_TEST_TMPDIR ${PROJECT_BINARY_DIR}/test_tmp/)
file(MAKE_DIRECTORY ${LANDER_TEST_TMPDIR})
function(lander_add_test name)
  cmake_parse_arguments(ARG "" "LABEL" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gmock GTest::gtest_main)
  target_compile_options(${name} PRIVATE ${LANDER_WARNINGS})
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST
    PROPERTIES LABELS ${ARG_LABEL} ENVIRONMENT "TEST_TMPDIR=${LANDER_TEST_TMPDIR}")
endfunction()
