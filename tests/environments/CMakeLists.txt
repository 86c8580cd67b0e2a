# environments/ tests: golden traces, physics sanity and behaviour, one file per environment.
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
  LIBS rlbridge_environments LABELS unit)
# The real binary serves each environment; `rlbridge check environment` runs its battery against it.
rlbridge_add_test(environments_serve_process_test
  SOURCES serve_process_test.cc ${PROJECT_SOURCE_DIR}/tests/check/check_process.cc
  LIBS nlohmann_json::nlohmann_json LABELS net)
target_compile_definitions(environments_serve_process_test PRIVATE RLBRIDGE_BINARY="$<TARGET_FILE:rlbridge>")
add_dependencies(environments_serve_process_test rlbridge)
