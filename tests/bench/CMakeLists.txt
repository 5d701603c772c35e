# lander_bench: speed figures (Google Benchmark), built with the project and run by hand, never by
# ctest. each tests/<module>/CMakeLists.txt adds its <module>_bench.cc with target_sources.
add_executable(lander_bench bench_main.cc)
target_link_libraries(lander_bench PRIVATE lander::sim benchmark::benchmark)
target_compile_options(lander_bench PRIVATE ${LANDER_WARNINGS})
