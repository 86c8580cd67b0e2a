# Google Benchmark programs (built when RLBRIDGE_BENCHMARKS is on). Run them by hand; they assert nothing.
add_executable(native_loop_bench native_loop_bench.cc)
target_link_libraries(native_loop_bench PRIVATE rlbridge_agents rlbridge_environments rlbridge_core
                      benchmark::benchmark benchmark::benchmark_main)
