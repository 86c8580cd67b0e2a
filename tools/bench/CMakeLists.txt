# tools/bench: measurements the `rlbridge bench` command reports (and tests exercise).
add_library(rlbridge_proxy_bench STATIC proxy_bench.cc)
target_link_libraries(rlbridge_proxy_bench PUBLIC rlbridge_proxies rlbridge_client rlbridge_core)
