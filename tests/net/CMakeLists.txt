# net tests: one rlbridge_add_test per binary.
rlbridge_add_test(relay_unit_tests
  SOURCES relay_test.cc
  LIBS rlbridge_relay LABELS unit)

# Tests of the `rlbridge core` binary over loopback (conformance to the reference traces, faults,
# concurrent sessions): they start the real binary with --port 0.
add_library(rlbridge_net_test_support STATIC
  support/child_process.cc
  support/core_process.cc
  support/raw_connection.cc
  support/scripted_peer.cc
  support/deterministic_components.cc
  support/client_session.cc
  support/trace_replay.cc
)
target_link_libraries(rlbridge_net_test_support PUBLIC rlbridge_client nlohmann_json::nlohmann_json)
# The rlbridge these tests start: this build's, or the one RLBRIDGE_TEST_BINARY names. The TSan run
# (tools/setup/test) starts the ASan build's, so that TSan covers the tests' own threads and the
# in-process server (server_unit_*) without compiling the whole binary a third time.
set(RLBRIDGE_TEST_BINARY "" CACHE FILEPATH "The rlbridge binary tests/net starts (empty: this build's)")
if(RLBRIDGE_TEST_BINARY)
  set(tested_rlbridge ${RLBRIDGE_TEST_BINARY})
else()
  set(tested_rlbridge $<TARGET_FILE:rlbridge>)
endif()
target_compile_definitions(rlbridge_net_test_support PUBLIC
  RLBRIDGE_BINARY="${tested_rlbridge}" RLBRIDGE_SHARED_DIR="${RLBRIDGE_SHARED_DIR}")
add_executable(rlbridge_test_peer support/test_peer_main.cc)
target_link_libraries(rlbridge_test_peer PRIVATE rlbridge_net_test_support)

rlbridge_add_test(net_conformance_tests SOURCES conformance_test.cc
  LIBS rlbridge_net_test_support LABELS net)
rlbridge_add_test(net_fault_tests SOURCES fault_test.cc
  LIBS rlbridge_net_test_support LABELS net)
target_compile_definitions(net_fault_tests PRIVATE RLBRIDGE_TEST_PEER="$<TARGET_FILE:rlbridge_test_peer>")
rlbridge_add_test(net_sessions_tests SOURCES sessions_test.cc
  LIBS rlbridge_net_test_support LABELS net)
foreach(t net_conformance_tests net_fault_tests net_sessions_tests)
  add_dependencies(${t} rlbridge_test_peer)
  if(NOT RLBRIDGE_TEST_BINARY)
    add_dependencies(${t} rlbridge)
  endif()
endforeach()

# In-process CoreServer tests (codec/net) with scripted peers over loopback, and its pure parts.
rlbridge_add_test(net_server_unit_tests
  SOURCES server_unit_session_test.cc server_unit_parts_test.cc
  LIBS rlbridge_net spdlog::spdlog LABELS unit)

rlbridge_add_test(net_allow_list_tests SOURCES allow_list_test.cc LIBS rlbridge_net LABELS unit)

# ChildProcess kills its child's process group, also from an aborting test (the helper aborts).
add_executable(rlbridge_abort_helper support/abort_helper_main.cc)
target_link_libraries(rlbridge_abort_helper PRIVATE rlbridge_net_test_support)
rlbridge_add_test(net_child_process_tests SOURCES child_process_test.cc
  LIBS rlbridge_net_test_support LABELS unit)
target_compile_definitions(net_child_process_tests PRIVATE RLBRIDGE_ABORT_HELPER="$<TARGET_FILE:rlbridge_abort_helper>")
add_dependencies(net_child_process_tests rlbridge_abort_helper)
