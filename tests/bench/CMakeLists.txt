# Google Benchmark programs (-DRLBRIDGE_BENCHMARKS=ON, the default); run by hand, not by CTest.
function(rlbridge_add_benchmark name)
  cmake_parse_arguments(B "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${B_SOURCES})
  target_link_libraries(${name} PRIVATE ${B_LIBS} benchmark::benchmark)
endfunction()

rlbridge_add_benchmark(wire_bench SOURCES wire_bench.cc LIBS rlbridge_codec)
