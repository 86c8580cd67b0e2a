# tools/bench: measurements the `rlbridge bench` command reports. Not yet added to the build by
# tools/CMakeLists.txt (the lead wires it into `rlbridge bench`); tests/proxies compiles
# proxy_bench.cc into proxies_rlglue_bench_tests meanwhile, so the function is exercised.
add_library(rlbridge_proxy_bench STATIC proxy_bench.cc)
target_link_libraries(rlbridge_proxy_bench PUBLIC rlbridge_proxies rlbridge_client rlbridge_core)
