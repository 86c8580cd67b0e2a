# libFuzzer targets (-DRLBRIDGE_FUZZ=ON, clang only). The fuzzers link a copy of the codec
# compiled with -fsanitize=fuzzer-no-link, so the code under test is coverage-instrumented while
# the regular rlbridge_codec stays untouched; only the fuzz targets link libFuzzer's main.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(WARNING "RLBRIDGE_FUZZ needs clang (e.g. CXX=clang++-14); fuzz targets skipped")
  return()
endif()

get_target_property(codec_sources rlbridge_codec SOURCES)
get_target_property(codec_dir rlbridge_codec SOURCE_DIR)
list(TRANSFORM codec_sources PREPEND "${codec_dir}/")
add_library(rlbridge_codec_fuzz STATIC ${codec_sources})
target_compile_options(rlbridge_codec_fuzz PRIVATE -fsanitize=fuzzer-no-link)

# One libFuzzer binary: rlbridge_add_fuzzer(name SOURCES file.cc ...)
function(rlbridge_add_fuzzer name)
  cmake_parse_arguments(F "" "" "SOURCES" ${ARGN})
  add_executable(${name} ${F_SOURCES})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${name} PRIVATE rlbridge_codec_fuzz)
endfunction()

rlbridge_add_fuzzer(fuzz_wire_decoder SOURCES fuzz_wire_decoder.cc)
rlbridge_add_fuzzer(fuzz_taskspec SOURCES fuzz_taskspec.cc)

# Everything tools/setup/test builds and runs for fuzzing.
add_custom_target(fuzz_targets DEPENDS fuzz_wire_decoder fuzz_taskspec)
