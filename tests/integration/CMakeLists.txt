# Integration tests: the real `rlbridge` binary, started as a process in a temporary folder.
rlbridge_add_test(integration_cli_run_test SOURCES cli_run_test.cc LIBS Threads::Threads LABELS integration)
target_compile_definitions(integration_cli_run_test PRIVATE RLBRIDGE_BINARY="$<TARGET_FILE:rlbridge>")
add_dependencies(integration_cli_run_test rlbridge)
