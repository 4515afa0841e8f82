# Benchmarks: never part of the tests, never gating CI. Each writes CSV next to where it runs.
find_package(benchmark REQUIRED)

add_library(formsim_bench_scenes STATIC bench_scenes.cpp)
target_link_libraries(formsim_bench_scenes PUBLIC formsim_engine)

add_executable(formsim_step_bench step_bench.cpp)
target_link_libraries(formsim_step_bench PRIVATE formsim_bench_scenes formsim_engine_internals benchmark::benchmark)

# What a scheme costs: the default, the same through the interface, the baselines.
add_executable(formsim_scheme_bench scheme_bench.cpp)
target_link_libraries(formsim_scheme_bench PRIVATE formsim_bench_scenes formsim_engine_internals benchmark::benchmark)

# The safety layer's cost, off against on at 100 and 1000 robots (the target: at most 1.3x).
add_executable(formsim_safety_bench safety_bench.cpp)
target_link_libraries(formsim_safety_bench PRIVATE formsim_bench_scenes benchmark::benchmark)

# Robots on their own clocks against the lock-step sample (execution_bench.cpp).
add_executable(formsim_execution_bench execution_bench.cpp)
target_link_libraries(formsim_execution_bench PRIVATE formsim_bench_scenes benchmark::benchmark)

# Renderer throughput (render_bench.cpp): drawing, PNG encoding, frames/s to PNG and mp4.
if(TARGET formsim_render)
  add_executable(formsim_render_bench render_bench.cpp)
  target_link_libraries(formsim_render_bench PRIVATE formsim_render benchmark::benchmark)
endif()

add_executable(formsim_fault_bench fault_bench.cpp)
target_link_libraries(formsim_fault_bench PRIVATE formsim_bench_scenes formsim_faults benchmark::benchmark)

# Sweep throughput, 1 vs 2 jobs (sweep_bench.cpp; run by hand, writes sweep_bench.csv).
add_executable(formsim_sweep_bench sweep_bench.cpp)
target_link_libraries(formsim_sweep_bench PRIVATE formsim_scenarios)
target_compile_definitions(formsim_sweep_bench PRIVATE FORMSIM_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")

# Paper case 1 through the library Session, whole and sample by sample: the C++ side of the
# Python overhead figure (python_overhead.py runs it and compares).
add_executable(formsim_session_bench session_bench.cpp)
target_link_libraries(formsim_session_bench PRIVATE formsim_scenarios benchmark::benchmark)
target_compile_definitions(formsim_session_bench PRIVATE FORMSIM_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")

# The robot stack on 1 and 2 threads, 10,000 robots (threads_bench.cpp; writes threads_bench.csv).
add_executable(formsim_threads_bench threads_bench.cpp)
target_link_libraries(formsim_threads_bench PRIVATE formsim_bench_scenes benchmark::benchmark)

# Team size 10 to 100,000, sparse and crowded: load time, ns per robot-step, real time,
# peak memory (scale_bench.cpp; writes scale_bench.csv).
add_executable(formsim_scale_bench scale_bench.cpp)
target_link_libraries(formsim_scale_bench PRIVATE formsim_scenarios)
