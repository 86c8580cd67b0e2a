# net tests: one rlbridge_add_test per binary.
rlbridge_add_test(relay_unit_tests
  SOURCES relay_test.cc
  LIBS rlbridge_relay LABELS unit)
