# The generated headers: core/version.h (version and plugin stamp; installed with the headers) and
# tools/cli/build_commit.h (the commit `rlbridge --version` prints). Included after every target
# exists, since it adds the generated folder to rlbridge_core's include path.
set(RLBRIDGE_GENERATED_DIR "${PROJECT_BINARY_DIR}/generated")
configure_file(${CMAKE_CURRENT_LIST_DIR}/version.h.in ${RLBRIDGE_GENERATED_DIR}/core/version.h @ONLY)

# Configure-time, as the version is: a commit made since the last configure shows after the next one.
set(RLBRIDGE_GIT_COMMIT unknown)
find_package(Git QUIET)
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} -C ${PROJECT_SOURCE_DIR} describe --always --dirty --abbrev=12
                  OUTPUT_VARIABLE described OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE git_result)
  if(git_result EQUAL 0 AND described)
    set(RLBRIDGE_GIT_COMMIT ${described})
  endif()
endif()
configure_file(${CMAKE_CURRENT_LIST_DIR}/build_commit.h.in ${RLBRIDGE_GENERATED_DIR}/tools/cli/build_commit.h @ONLY)

target_include_directories(rlbridge_core PUBLIC $<BUILD_INTERFACE:${RLBRIDGE_GENERATED_DIR}>)
target_include_directories(rlbridge_plugin INTERFACE $<BUILD_INTERFACE:${RLBRIDGE_GENERATED_DIR}>)
if(TARGET rlbridge)  # not under scikit-build-core (SKBUILD), which builds the Python module alone
  target_include_directories(rlbridge PRIVATE ${RLBRIDGE_GENERATED_DIR})
endif()
