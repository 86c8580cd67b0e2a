# proxies/: native components backed by remote RL-Glue peers, and the adapters that serve native
# components to an RL-Glue core. An OBJECT library like agents/, so components registered here
# (RLBRIDGE_REGISTER_*) reach every program that links it.
add_library(rlbridge_proxies OBJECT
  control_messages.cc
)
target_link_libraries(rlbridge_proxies PUBLIC rlbridge_core rlbridge_codec)
