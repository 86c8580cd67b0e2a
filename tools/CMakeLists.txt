# tools/: the rlbridge command line. It parses flags, wires objects and prints; no protocol logic.
# Each subcommand is one file in cli/ that registers itself (see cli/command.h).
add_executable(rlbridge
  cli/main.cc
  cli/decode_command.cc
)
target_link_libraries(rlbridge PRIVATE rlbridge_codec CLI11::CLI11 spdlog::spdlog Threads::Threads)
# `rlbridge decode` falls back to a transcript in the shared reference folder.
target_compile_definitions(rlbridge PRIVATE RLBRIDGE_SHARED_DIR="${RLBRIDGE_SHARED_DIR}")
# `rlbridge bench`: the loopback floor and steps/s through the core, with codec/client peers.
target_sources(rlbridge PRIVATE cli/bench_command.cc cli/bench_loopback.cc cli/bench_session.cc)
target_link_libraries(rlbridge PRIVATE rlbridge_client)
