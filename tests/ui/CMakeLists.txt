# ui tests: the HTTP/WebSocket protocol of `rlbridge ui` (tools/ui/API.md) without a browser.
add_library(rlbridge_ui_test_client STATIC ui_client.cc)
target_link_libraries(rlbridge_ui_test_client PUBLIC Boost::system nlohmann_json::nlohmann_json Threads::Threads)

rlbridge_add_test(ui_protocol_tests SOURCES ui_protocol_test.cc
  LIBS rlbridge_ui rlbridge_ui_test_client rlbridge_net_test_support rlbridge_agents rlbridge_environments rlbridge_presenters
  LABELS net)
add_dependencies(ui_protocol_tests rlbridge)

rlbridge_add_test(core_ui_tests SOURCES core_ui_test.cc
  LIBS rlbridge_ui_test_client rlbridge_net_test_support LABELS net)
add_dependencies(core_ui_tests rlbridge)

rlbridge_add_test(ui_allocation_tests SOURCES ui_allocation_test.cc
  LIBS rlbridge_ui rlbridge_agents rlbridge_environments rlbridge_presenters LABELS allocation)
