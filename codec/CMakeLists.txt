# codec/: the RL-Glue wire protocol and Task Spec 3.0, sans-I/O (no sockets, no clocks).
add_library(rlbridge_codec
  wire/codes.cc
  wire/error.cc
  wire/frame_decoder.cc
  wire/parse.cc
  wire/encoder.cc
  wire/stream.cc
  wire/format.cc
  wire/transcript.cc
  wire/transcript_replay.cc
  taskspec/taskspec.cc
)
target_compile_features(rlbridge_codec PUBLIC cxx_std_20)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/net/CMakeLists.txt)
  add_subdirectory(net)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/client/CMakeLists.txt)
  add_subdirectory(client)
endif()
