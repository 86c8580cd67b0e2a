# environments/ tests: golden traces, physics sanity and behaviour, one file per environment.
rlbridge_add_test(environments_cart_pole_swing_up_test SOURCES cart_pole_swing_up_test.cc
  LIBS rlbridge_environments rlbridge_proxies LABELS unit)
rlbridge_add_test(environments_robot_weightlifting_test SOURCES robot_weightlifting_test.cc
  LIBS rlbridge_environments rlbridge_proxies LABELS unit)
