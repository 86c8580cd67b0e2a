# proxies tests: one rlbridge_add_test per binary.
rlbridge_add_test(proxies_control_messages_tests
  SOURCES control_messages_test.cc
  LIBS rlbridge_proxies LABELS unit)
rlbridge_add_test(proxies_description_taskspec_tests
  SOURCES description_taskspec_test.cc
  LIBS rlbridge_proxies LABELS unit)
rlbridge_add_test(proxies_serve_adapter_tests
  SOURCES serve_agent_test.cc serve_environment_test.cc
  LIBS rlbridge_proxies rlbridge_agents rlbridge_environments LABELS unit)
# Own binary: it replaces the global operator new to count allocations.
rlbridge_add_test(proxies_serve_allocation_tests
  SOURCES serve_allocation_test.cc
  LIBS rlbridge_proxies rlbridge_agents rlbridge_environments LABELS allocation)
# The served agent through codec/client's real socket loop, against an in-test acceptor.
rlbridge_add_test(proxies_serve_socket_tests
  SOURCES serve_socket_test.cc
  LIBS rlbridge_proxies rlbridge_agents rlbridge_environments Boost::system LABELS net)
# Whole processes: rlbridge core, serve-env, serve-agent / the Python agent, experiment.
rlbridge_add_test(proxies_serve_process_tests
  SOURCES serve_process_test.cc
  LIBS rlbridge_net_test_support LABELS net)
find_package(Python3 REQUIRED COMPONENTS Interpreter)
target_compile_definitions(proxies_serve_process_tests PRIVATE RLBRIDGE_PYTHON="${Python3_EXECUTABLE}"
  RLBRIDGE_PYTHON_PEER="${PROJECT_SOURCE_DIR}/tests/python/rlglue_peer.py")
add_dependencies(proxies_serve_process_tests rlbridge)
# The rlglue proxies (RLGlueAgent / RLGlueEnvironment) against scripted remotes on loopback.
rlbridge_add_test(proxies_rlglue_agent_tests
  SOURCES rlglue_agent_test.cc
  LIBS rlbridge_proxies rlbridge_reporting rlbridge_client LABELS net)
rlbridge_add_test(proxies_rlglue_environment_tests
  SOURCES rlglue_environment_test.cc
  LIBS rlbridge_proxies rlbridge_reporting rlbridge_client LABELS net)
# The proxies' listener against port probes and sources outside the allow-list.
rlbridge_add_test(proxies_rlglue_listener_tests
  SOURCES rlglue_listener_test.cc
  LIBS rlbridge_proxies rlbridge_client LABELS net)
# `rlbridge run` with an rlglue proxy facing the Python peer as a separate process.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
rlbridge_add_test(proxies_rlglue_process_tests
  SOURCES rlglue_process_test.cc
  LIBS rlbridge_net_test_support LABELS net)
target_compile_definitions(proxies_rlglue_process_tests PRIVATE
  RLBRIDGE_PYTHON="${Python3_EXECUTABLE}"
  RLBRIDGE_PYTHON_PEER="${PROJECT_SOURCE_DIR}/tests/python/rlglue_peer.py")
add_dependencies(proxies_rlglue_process_tests rlbridge)
# tools/bench's proxy-path measurement with a small count (compiled in until tools/ builds bench/).
rlbridge_add_test(proxies_rlglue_bench_tests
  SOURCES proxy_bench_test.cc ${PROJECT_SOURCE_DIR}/tools/bench/proxy_bench.cc
  LIBS rlbridge_proxies rlbridge_client LABELS net)
# Own binary: it replaces the global operator new to count the proxies' allocations per step.
rlbridge_add_test(proxies_rlglue_allocation_tests
  SOURCES rlglue_allocation_test.cc
  LIBS rlbridge_proxies rlbridge_client LABELS allocation)
