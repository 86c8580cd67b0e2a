# codec tests: one rlbridge_add_test per binary.
rlbridge_add_test(wire_unit_tests
  SOURCES wire_layout_test.cc wire_frame_decoder_test.cc wire_parse_test.cc wire_format_test.cc wire_transcript_test.cc
          wire_double_exact_test.cc
  LIBS rlbridge_codec LABELS unit)

rlbridge_add_test(taskspec_test
  SOURCES taskspec_parse_test.cc taskspec_emit_test.cc taskspec_reference_cases_test.cc
  LIBS rlbridge_codec nlohmann_json::nlohmann_json LABELS unit)

rlbridge_add_test(wire_replay_tests SOURCES wire_replay_test.cc LIBS rlbridge_codec LABELS unit)

# Replaces the global operator new to count allocations, hence a binary of its own.
rlbridge_add_test(wire_alloc_tests SOURCES wire_alloc_test.cc LIBS rlbridge_codec LABELS allocation)
