# tests/environments: one binary per environment's tests, plus the allocation tests (own binaries:
# they replace the global operator new).

# ---- Kimura's robot, continuous labyrinth, triple inverted pendulum (helper envs-b).
rlbridge_add_test(environments_kimura_robot_test SOURCES kimura_robot_test.cc
  LIBS rlbridge_environments rlbridge_core LABELS unit)
rlbridge_add_test(environments_continuous_labyrinth_test SOURCES continuous_labyrinth_test.cc
  LIBS rlbridge_environments rlbridge_core LABELS unit)
rlbridge_add_test(environments_triple_inverted_pendulum_test SOURCES triple_inverted_pendulum_test.cc
  LIBS rlbridge_environments rlbridge_core LABELS unit)
rlbridge_add_test(environments_b_allocation_test SOURCES environments_b_allocation_test.cc
  LIBS rlbridge_environments rlbridge_core LABELS unit)
# Each environment served by `rlbridge serve-env` passes `rlbridge check environment`.
rlbridge_add_test(environments_b_served_test
  SOURCES environments_b_served_test.cc ${PROJECT_SOURCE_DIR}/tests/check/check_process.cc
  LIBS rlbridge_net_test_support rlbridge_proxies rlbridge_agents rlbridge_environments LABELS net)
add_dependencies(environments_b_served_test rlbridge)
