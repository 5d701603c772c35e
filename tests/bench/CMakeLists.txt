# lander_bench: speed figures, built with the project and run by hand, never by ctest
add_executable(lander_bench bench_main.cc sim_bench.cc)
target_link_libraries(lander_bench PRIVATE lander::sim benchmark::benchmark)
target_compile_options(lander_bench PRIVATE ${LANDER_WARNINGS})
