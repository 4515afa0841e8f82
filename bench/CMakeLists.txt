# Benchmarks: never part of the tests, never gating CI. Each writes CSV next to where it runs.
find_package(benchmark REQUIRED)

add_library(formsim_bench_scenes STATIC bench_scenes.cpp)
target_link_libraries(formsim_bench_scenes PUBLIC formsim_engine)

add_executable(formsim_step_bench step_bench.cpp)
target_link_libraries(formsim_step_bench PRIVATE formsim_bench_scenes benchmark::benchmark)
