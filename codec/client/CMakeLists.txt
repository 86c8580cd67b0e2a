# codec/client: the client side of RL-Glue (agent, environment and experiment connections) over
# blocking Asio sockets; the wire format itself comes from rlbridge_codec.
add_library(rlbridge_client
  errors.cc
  connection_options.cc
  transport.cc
  agent_client.cc
  environment_client.cc
  experiment.cc
)
target_link_libraries(rlbridge_client PUBLIC rlbridge_codec Boost::system spdlog::spdlog Threads::Threads)
