# tests/environments: golden traces, physics sanity and behaviour, one binary per environment; the
# allocation tests are binaries of their own (they replace the global operator new).

# ---- Cart-pole swing-up, robot weightlifting, mountain car, acrobot (helper envs-a).
rlbridge_add_test(environments_cart_pole_swing_up_test SOURCES cart_pole_swing_up_test.cc
  LIBS rlbridge_environments rlbridge_proxies LABELS unit)
rlbridge_add_test(environments_robot_weightlifting_test SOURCES robot_weightlifting_test.cc
  LIBS rlbridge_environments rlbridge_proxies LABELS unit)
rlbridge_add_test(environments_mountain_car_test SOURCES mountain_car_test.cc
  LIBS rlbridge_environments rlbridge_proxies LABELS unit)
rlbridge_add_test(environments_acrobot_test SOURCES acrobot_test.cc
  LIBS rlbridge_environments rlbridge_proxies LABELS unit)
# Own binary: it replaces the global operator new to count allocations per step.
rlbridge_add_test(environments_allocation_test SOURCES allocation_test.cc
  LIBS rlbridge_environments LABELS allocation)
# The real binary serves each environment; `rlbridge check environment` runs its battery against it.
rlbridge_add_test(environments_serve_process_test
  SOURCES serve_process_test.cc ${PROJECT_SOURCE_DIR}/tests/check/check_process.cc
  LIBS nlohmann_json::nlohmann_json LABELS net)
target_compile_definitions(environments_serve_process_test PRIVATE RLBRIDGE_BINARY="$<TARGET_FILE:rlbridge>")
add_dependencies(environments_serve_process_test rlbridge)

# ---- Kimura's robot, continuous labyrinth, triple inverted pendulum (helper envs-b).
rlbridge_add_test(environments_kimura_robot_test SOURCES kimura_robot_test.cc
  LIBS rlbridge_environments rlbridge_core LABELS unit)
rlbridge_add_test(environments_continuous_labyrinth_test SOURCES continuous_labyrinth_test.cc
  LIBS rlbridge_environments rlbridge_core LABELS unit)
rlbridge_add_test(environments_triple_inverted_pendulum_test SOURCES triple_inverted_pendulum_test.cc
  LIBS rlbridge_environments rlbridge_core LABELS unit)
rlbridge_add_test(environments_b_allocation_test SOURCES environments_b_allocation_test.cc
  LIBS rlbridge_environments rlbridge_core LABELS allocation)
# Each environment served by `rlbridge serve-env` passes `rlbridge check environment`.
rlbridge_add_test(environments_b_served_test
  SOURCES environments_b_served_test.cc ${PROJECT_SOURCE_DIR}/tests/check/check_process.cc
  LIBS rlbridge_net_test_support rlbridge_proxies rlbridge_agents rlbridge_environments LABELS net)
add_dependencies(environments_b_served_test rlbridge)

# ---- Half-Cheetah (helper cheetah): golden traces, robustness, contacts, allocation, served.
rlbridge_add_test(environments_half_cheetah_test SOURCES half_cheetah_test.cc
  LIBS rlbridge_environments rlbridge_core LABELS unit)
# Own binary: it replaces operator new and malloc to count allocations per step.
rlbridge_add_test(environments_half_cheetah_allocation_test SOURCES half_cheetah_allocation_test.cc
  LIBS rlbridge_agents rlbridge_environments rlbridge_core LABELS allocation)
# `rlbridge serve-env half-cheetah` passes `rlbridge check environment`; the Python peer's agent runs on it.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
rlbridge_add_test(environments_half_cheetah_served_test
  SOURCES half_cheetah_served_test.cc ${PROJECT_SOURCE_DIR}/tests/check/check_process.cc
  LIBS rlbridge_net_test_support rlbridge_proxies rlbridge_environments LABELS net)
target_compile_definitions(environments_half_cheetah_served_test PRIVATE RLBRIDGE_PYTHON="${Python3_EXECUTABLE}"
  RLBRIDGE_PYTHON_PEER="${PROJECT_SOURCE_DIR}/tests/python/rlglue_peer.py")
add_dependencies(environments_half_cheetah_served_test rlbridge)
# ---- The octopus arm (helper octopus).
rlbridge_add_test(environments_octopus_test SOURCES octopus_test.cc
  LIBS rlbridge_environments rlbridge_proxies LABELS unit)
rlbridge_add_test(environments_octopus_soak_test SOURCES octopus_soak_test.cc
  LIBS rlbridge_environments rlbridge_core LABELS slow)
# Own binary: it replaces operator new and malloc to count allocations per step of a whole run.
rlbridge_add_test(environments_octopus_allocation_test SOURCES octopus_allocation_test.cc
  LIBS rlbridge_agents rlbridge_environments rlbridge_core LABELS allocation)
# The served arm against `rlbridge check environment` and the Python peer, and `rlbridge run` on it.
rlbridge_add_test(environments_octopus_served_test
  SOURCES octopus_served_test.cc ${PROJECT_SOURCE_DIR}/tests/check/check_process.cc
  LIBS rlbridge_net_test_support LABELS net)
target_compile_definitions(environments_octopus_served_test PRIVATE RLBRIDGE_PYTHON="${Python3_EXECUTABLE}"
  RLBRIDGE_PYTHON_PEER="${PROJECT_SOURCE_DIR}/tests/python/rlglue_peer.py")
add_dependencies(environments_octopus_served_test rlbridge)
# ---- Double inverted pendulum (Bogdanov 2004) and the coffee task (Boutilier et al. 1995) (helper paperenvs).
rlbridge_add_test(environments_double_inverted_pendulum_test SOURCES double_inverted_pendulum_test.cc
  LIBS rlbridge_environments rlbridge_core LABELS unit)
rlbridge_add_test(environments_coffee_test SOURCES coffee_test.cc
  LIBS rlbridge_environments rlbridge_core LABELS unit)
rlbridge_add_test(environments_paper_allocation_test SOURCES paper_environments_allocation_test.cc
  LIBS rlbridge_environments rlbridge_core LABELS allocation)
rlbridge_add_test(environments_paper_served_test
  SOURCES paper_environments_served_test.cc ${PROJECT_SOURCE_DIR}/tests/check/check_process.cc
  LIBS nlohmann_json::nlohmann_json LABELS net)
target_compile_definitions(environments_paper_served_test PRIVATE RLBRIDGE_BINARY="$<TARGET_FILE:rlbridge>")
add_dependencies(environments_paper_served_test rlbridge)
# ---- Gymnasium's classic control in C++ (helper classic, issue 18 §4).
rlbridge_add_test(environments_classic_control_test SOURCES classic_control_test.cc
  LIBS rlbridge_environments rlbridge_core LABELS unit)
rlbridge_add_test(environments_classic_control_allocation_test SOURCES classic_control_allocation_test.cc
  LIBS rlbridge_environments rlbridge_core LABELS allocation)
# The oracle: this harness steps the C++ environments from a plan, the Python test steps Gymnasium
# itself (from the project venv) from the same states and seeds and compares every number.
add_executable(classic_control_oracle classic_control_oracle.cc)
target_link_libraries(classic_control_oracle PRIVATE rlbridge_environments)
add_test(NAME environments_classic_control_oracle
         COMMAND ${RLBRIDGE_VENV_PYTHON} -m unittest -v classic_control_oracle_test
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(environments_classic_control_oracle PROPERTIES LABELS "python"
  ENVIRONMENT "RLBRIDGE_CLASSIC_ORACLE=$<TARGET_FILE:classic_control_oracle>")
