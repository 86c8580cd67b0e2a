# proxies/conformance: the batteries of `rlbridge check` (agent, environment, experiment) over one
# accepted RL-Glue connection. Codec-independent: it speaks the wire through rlbridge_codec, plays
# the core toward an experiment with codec/relay's glue logic, and knows no CLI.
add_library(rlbridge_conformance
  report.cc
  probe_link.cc
  probe_session.cc
  probe_values.cc
  agent_battery.cc
  environment_battery.cc
  experiment_battery.cc
)
target_link_libraries(rlbridge_conformance PUBLIC rlbridge_codec rlbridge_relay Boost::system Threads::Threads
                                           PRIVATE nlohmann_json::nlohmann_json)
target_link_libraries(rlbridge_conformance PUBLIC rlbridge_peer_acceptor)
