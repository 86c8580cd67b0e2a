# Each area's tests live in their own folder; tests that need ../shared skip with a message when it
# is absent (RLBRIDGE_SHARED_DIR).
include(GoogleTest)

# The sanitizer runs (tools/setup/test) build only what they run: the test binaries labelled unit
# or net, which rlbridge_add_test makes this target depend on, and the binary they start. Tests that
# count heap allocations per step carry the label allocation instead: that is a property of the
# Release build (ASan brings its own allocator), and they run in the plain build alone.
add_custom_target(rlbridge_unit_and_net_tests)

# 1 in a sanitizer build (RLBRIDGE_SANITIZE is a list such as address,undefined, which a generator
# expression would split at the comma).
if(RLBRIDGE_SANITIZE)
  set(rlbridge_sanitized 1)
else()
  set(rlbridge_sanitized 0)
endif()

# A test binary linked with GoogleTest's main, registered with CTest one test case at a time.
function(rlbridge_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  if("unit" IN_LIST T_LABELS OR "net" IN_LIST T_LABELS)
    add_dependencies(rlbridge_unit_and_net_tests ${name})
  endif()
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main GTest::gmock)
  target_compile_definitions(${name} PRIVATE RLBRIDGE_SHARED_DIR="${RLBRIDGE_SHARED_DIR}"
                                             RLBRIDGE_SANITIZED=${rlbridge_sanitized})  # support/sanitizer_scale.h
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${T_LABELS}")
endfunction()

foreach(area codec core net proxies integration check environments agents learning presenters)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()

if(RLBRIDGE_FUZZ AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/CMakeLists.txt)
  add_subdirectory(fuzz)
endif()
if(RLBRIDGE_BENCHMARKS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()

# The Python RL-Glue test peer's own self-test (on the python/rlglue package; its end-to-end
# runs use the rlbridge core).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/python/test_rlglue_peer.py)
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  add_test(NAME python_peer_selftest
           COMMAND ${Python3_EXECUTABLE} -m unittest discover -s ${CMAKE_CURRENT_SOURCE_DIR}/python -p "test_*.py" -v)
  set_tests_properties(python_peer_selftest PROPERTIES LABELS "python"
                       ENVIRONMENT "RLBRIDGE_SHARED_DIR=${RLBRIDGE_SHARED_DIR};RLBRIDGE_BINARY=$<TARGET_FILE:rlbridge>;RLBRIDGE_REQUIRE_BINARY=1")
endif()
# The Python 3 RL-Glue codec package's tests (python/CMakeLists.txt).
if(EXISTS ${PROJECT_SOURCE_DIR}/python/CMakeLists.txt)
  add_subdirectory(${PROJECT_SOURCE_DIR}/python ${CMAKE_BINARY_DIR}/python)
endif()

# Learning-curve plots (tools/plot); after net, whose process helper the end-to-end test uses.
add_subdirectory(plot)

# Plugins, the installed package and the .deb (issue 12).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/package/CMakeLists.txt)
  add_subdirectory(package)
endif()

# rlbridge ui's protocol tests (tools/ui): they start the real binary too.
add_subdirectory(ui)
# The ui page in a real browser (node + Chromium), apart from the C++ ui tests.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/ui/browser/CMakeLists.txt)
  add_subdirectory(ui/browser)
endif()
# A real one-node Slurm for `rlbridge sweep --launcher slurm` (labels slurm, slow: ~25 s; skips without the daemons).
add_subdirectory(slurm)
