# tools/bench: measurements the `rlbridge bench` command reports (and tests exercise).
add_library(rlbridge_proxy_bench STATIC proxy_bench.cc)
target_link_libraries(rlbridge_proxy_bench PUBLIC rlbridge_proxies rlbridge_client rlbridge_core)

# The core's own cost: RSS over a 10^7-step soak, CPU per relayed step and aggregate steps/s for
# 1/2/4/8 sessions. A program to run by hand (it starts the rlbridge binary it is given).
add_executable(rlbridge_core_bench core_bench.cc)
target_link_libraries(rlbridge_core_bench PRIVATE rlbridge_codec Threads::Threads)
