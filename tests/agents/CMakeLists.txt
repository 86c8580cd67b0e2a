# agents/ and agents/tools/ tests.
rlbridge_add_test(agents_tools_test SOURCES mlp_test.cc samplers_test.cc LIBS rlbridge_agent_tools LABELS unit)
