# codec/relay: the glue logic as a sans-I/O state machine (no sockets, no clock), beside the wire
# codec it speaks. Defined here because codec/CMakeLists.txt includes only net/.
add_library(rlbridge_relay
  ../relay/relay.cc
)
target_link_libraries(rlbridge_relay PUBLIC rlbridge_codec)
