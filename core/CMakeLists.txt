# core/: Agent / Environment / Experiment, parameters, registry, reporting; no sockets.
add_library(rlbridge_core STATIC
  experiment.cc
  parameter.cc
  registry.cc
  rng.cc
  types.cc
)
target_link_libraries(rlbridge_core PUBLIC Threads::Threads)

# Reporting, runs and run configuration build on rlbridge_core, each with its own CMakeLists.txt.
foreach(area reporting runs config)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
