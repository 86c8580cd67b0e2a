cmake_minimum_required(VERSION 3.25)
project(rlbridge VERSION 0.1.0 LANGUAGES CXX)

# One option per build flavour the test command uses: plain, sanitizers, fuzzing.
set(RLBRIDGE_SANITIZE "" CACHE STRING "Sanitizers to build with: empty, 'address,undefined' or 'thread'")
option(RLBRIDGE_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
option(RLBRIDGE_BENCHMARKS "Build the Google Benchmark programs" ON)
# scikit-build-core (pip install . at the repository root, pyproject.toml) defines SKBUILD: then only
# the libraries the Python module rlbridge._native needs are built, no tests, tools or benchmarks.
if(DEFINED SKBUILD)
  set(RLBRIDGE_BENCHMARKS OFF CACHE BOOL "" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# A developer's ccache, where there is one, makes rebuilds in fresh worktrees cheap; CI has none.
find_program(RLBRIDGE_CCACHE ccache)
if(RLBRIDGE_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${RLBRIDGE_CCACHE})
endif()
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

add_compile_options(-Wall -Wextra -Wpedantic)
# GCC 12 at -O3 reports -Wrestrict and -Warray-bounds inside libstdc++'s string and vector code
# that are false positives (GCC bugs 105329 and 105651, fixed in GCC 13); -O2 builds clean.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG")
endif()
if(RLBRIDGE_SANITIZE)
  add_compile_options(-fsanitize=${RLBRIDGE_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${RLBRIDGE_SANITIZE})
endif()

find_package(Threads REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS system)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(spdlog REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(GTest REQUIRED)
# cairo draws the presenters' pictures (PNG and SVG); Debian's libcairo2-dev ships only pkg-config files.
find_package(PkgConfig REQUIRED)
pkg_check_modules(Cairo REQUIRED IMPORTED_TARGET cairo)
# libpng (a dependency of libcairo2-dev) encodes the frames at a faster zlib level than cairo's writer.
pkg_check_modules(Png REQUIRED IMPORTED_TARGET libpng)
if(RLBRIDGE_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()

# Every header is included by its path from the repository root: "codec/wire/decoder.h".
include_directories(${PROJECT_SOURCE_DIR})

# The virtual environment of the Python side (tools/setup/python-venv.sh makes it, pinned by
# python/requirements.txt): the Gymnasium and native-module tests run in it.
set(RLBRIDGE_PYTHON_VENV "${CMAKE_BINARY_DIR}/venv" CACHE PATH "The Python venv with python/requirements.txt installed")
set(RLBRIDGE_VENV_PYTHON "${RLBRIDGE_PYTHON_VENV}/bin/python")

# Where the shared reference data lives (tests skip with a message when it is absent).
set(RLBRIDGE_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH "The shared/ folder beside the checkout")

enable_testing()

add_subdirectory(codec)
add_subdirectory(core)
add_subdirectory(environments)
add_subdirectory(environments/presenters)
add_subdirectory(agents)
# The native Python module rlbridge._native (python/native): under scikit-build-core, and in a
# normal build whenever the venv has nanobind, so the Python tests run against this build's libraries.
add_subdirectory(python/native)
if(NOT DEFINED SKBUILD)
  add_subdirectory(proxies)
  add_subdirectory(tools)
  add_subdirectory(tests)
endif()

# Generated headers (version, plugin stamp, commit), then install rules, the CMake package and CPack.
include(cmake/rlbridgeVersion.cmake)
if(NOT DEFINED SKBUILD)  # the wheel holds the Python package alone (python/native installs it)
  include(cmake/rlbridgeInstall.cmake)
endif()
