# tests/check: `rlbridge check` (proxies/conformance) as a process against real components: the
# Python peer, our own serve-agent / serve-env / experiment, and broken_peer.py's faulty peers.
find_package(Python3 REQUIRED COMPONENTS Interpreter)

rlbridge_add_test(check_test
  SOURCES check_test.cc check_process.cc
  LIBS nlohmann_json::nlohmann_json
  LABELS net)
target_compile_definitions(check_test PRIVATE
  RLBRIDGE_BINARY="$<TARGET_FILE:rlbridge>"
  RLBRIDGE_PYTHON="${Python3_EXECUTABLE}"
  RLBRIDGE_PEER_SCRIPT="${PROJECT_SOURCE_DIR}/tests/python/rlglue_peer.py"
  RLBRIDGE_BROKEN_PEER_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/broken_peer.py")
add_dependencies(check_test rlbridge)

rlbridge_add_test(probe_values_test
  SOURCES probe_values_test.cc
  LIBS rlbridge_conformance
  LABELS check)
