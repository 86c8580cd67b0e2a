# proxies/: native components backed by remote RL-Glue peers, and the adapters that serve native
# components to an RL-Glue core. An OBJECT library like agents/, so components registered here
# (RLBRIDGE_REGISTER_*) reach every program that links it.
# The accept loop of the single-peer listeners (the rlglue proxies, `rlbridge check`): allow-list,
# port probes skipped.
add_library(rlbridge_peer_acceptor peer_acceptor.cc)
target_link_libraries(rlbridge_peer_acceptor PUBLIC rlbridge_net rlbridge_codec Boost::system PRIVATE spdlog::spdlog)

add_library(rlbridge_proxies OBJECT
  control_messages.cc
  description_taskspec.cc
  served_component.cc
  serve_agent.cc
  serve_environment.cc
  remote_peer.cc
  rlglue_agent.cc
  rlglue_environment.cc
)
target_link_libraries(rlbridge_proxies PUBLIC rlbridge_core rlbridge_codec)
# The accepting socket of the rlglue proxies (remote_peer.cc).
target_link_libraries(rlbridge_proxies PUBLIC Boost::system spdlog::spdlog Threads::Threads)
# The served agent and environment run inside codec/client's agent and environment loops.
target_link_libraries(rlbridge_proxies PUBLIC rlbridge_client)
target_link_libraries(rlbridge_proxies PUBLIC rlbridge_peer_acceptor)
# `rlbridge check`'s conformance batteries (their own library, proxies/conformance/).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/conformance/CMakeLists.txt)
  add_subdirectory(conformance)
endif()
