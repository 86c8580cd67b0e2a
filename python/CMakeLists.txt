# The Python 3 RL-Glue codec (python/rlglue): its tests under CTest, each a `python3 -m unittest`
# of python/tests. The through-core tests start the rlbridge binary built here.
find_package(Python3 REQUIRED COMPONENTS Interpreter)

# The first of CMake's Python and Debian's /usr/bin/python3 that has every module in `modules`
# (tools/setup/install-deps.sh installs python3-numpy, -pip, -setuptools, -venv); CMake's Python
# when none has them, so that the test runs and says what is missing instead of vanishing.
function(rlbridge_python_with modules out)
  foreach(candidate ${Python3_EXECUTABLE} /usr/bin/python3)
    execute_process(COMMAND ${candidate} -c "import importlib.util, sys; sys.exit(any(importlib.util.find_spec(m) is None for m in sys.argv[1:]))" ${modules}
                    RESULT_VARIABLE missing OUTPUT_QUIET ERROR_QUIET)
    if(missing EQUAL 0)
      set(${out} ${candidate} PARENT_SCOPE)
      return()
    endif()
  endforeach()
  message(WARNING "no Python 3 with ${modules}: the tests that need them will fail (run tools/setup/install-deps.sh)")
  set(${out} ${Python3_EXECUTABLE} PARENT_SCOPE)
endfunction()
rlbridge_python_with("numpy" numpy_python)
rlbridge_python_with("ensurepip;pip;setuptools;venv;wheel" pip_python)

set(test_dir ${CMAKE_CURRENT_SOURCE_DIR}/tests)
set(test_env RLBRIDGE_SHARED_DIR=${RLBRIDGE_SHARED_DIR} RLBRIDGE_BINARY=$<TARGET_FILE:rlbridge>
    RLBRIDGE_REQUIRE_BINARY=1)
function(rlbridge_add_python_test name python labels)
  cmake_parse_arguments(T "" "" "MODULES;ENV" ${ARGN})
  add_test(NAME ${name} COMMAND ${python} -m unittest -v ${T_MODULES} WORKING_DIRECTORY ${test_dir})
  set_tests_properties(${name} PROPERTIES LABELS "${labels}" ENVIRONMENT "${test_env};${T_ENV}")
endfunction()

# Label "python" only where no rlbridge binary is involved, so the sanitizer runs (-L 'unit|net')
# do not repeat them; the through-core test is "net" too (Python clients against the core).
# Bytes, loaders, experiment API, task specs, the pure (no NumPy) path: no rlbridge needed.
rlbridge_add_python_test(python_codec_unit ${Python3_EXECUTABLE} "python"
  MODULES test_wire test_client test_taskspec test_numpy)
# The reference programs on this package against recorded C-codec sessions, byte for byte.
rlbridge_add_python_test(python_codec_trace_replay ${Python3_EXECUTABLE} "python"
  MODULES test_trace_replay)
# The reference test suites, the skeleton example and a mixed Python/C++ experiment through
# `rlbridge core`.
rlbridge_add_python_test(python_codec_reference_programs ${Python3_EXECUTABLE} "python;net"
  MODULES test_through_core)
# The NumPy path, unit and trace replay, under a Python that has NumPy (required here).
rlbridge_add_python_test(python_codec_numpy ${numpy_python} "python"
  MODULES test_numpy test_trace_replay.ProgramReplayTest.test_every_deterministic_session_is_byte_identical_with_numpy
  ENV RLBRIDGE_REQUIRE_NUMPY=1)
# `pip install --no-build-isolation --no-index ./python` into a fresh venv, then test_1 through
# the core with the installed package (about 10 s).
rlbridge_add_python_test(python_codec_pip_install ${pip_python} "python"
  MODULES test_pip_install ENV RLBRIDGE_PIP_PYTHON=${pip_python} RLBRIDGE_REQUIRE_PIP=1)

# The native module rlbridge (python/rlbridge + rlbridge._native, python/native): pytest in the
# project venv against this build's module (RLBRIDGE_NATIVE_DIR) and this checkout's Python files.
# "python" only: the module is not built under the sanitizers.
if(TARGET _native)
  set(native_env PYTHONPATH=${CMAKE_CURRENT_SOURCE_DIR} RLBRIDGE_NATIVE_DIR=$<TARGET_FILE_DIR:_native>
      PYTHONDONTWRITEBYTECODE=1)
  if(TARGET rlbridge)  # the CLI, whose `rlbridge run` reports rlbridge.run's must equal
    list(APPEND native_env RLBRIDGE_CLI=$<TARGET_FILE:rlbridge>)
  endif()
  if(TARGET rlbridge_test_plugin_corridor)
    list(APPEND native_env RLBRIDGE_TEST_PLUGIN=$<TARGET_FILE:rlbridge_test_plugin_corridor>)
  endif()
  # The registry, every environment through Gymnasium's check_env, make/make_vec, bad input.
  add_test(NAME python_native_module
           COMMAND ${RLBRIDGE_VENV_PYTHON} -m pytest -q -p no:cacheprovider ${test_dir}/native_module
           WORKING_DIRECTORY ${test_dir}/native_module)
  set_tests_properties(python_native_module PROPERTIES LABELS "python" ENVIRONMENT "${native_env}")
  # rlbridge.run's neural actor-critic learning Gymnasium's own CartPole-v1 over several seeds.
  add_test(NAME python_native_agent_learning
           COMMAND ${RLBRIDGE_VENV_PYTHON} -m pytest -q -p no:cacheprovider ${test_dir}/native_learning
           WORKING_DIRECTORY ${test_dir}/native_learning)
  set_tests_properties(python_native_agent_learning PROPERTIES LABELS "python;learning" TIMEOUT 120
                       ENVIRONMENT "${native_env}")
  # `pip install --no-build-isolation .` of the repository into a fresh venv (the project venv's
  # packages as its build and run dependencies), reusing BUILD/skbuild, the build folder the setup
  # scripts' install leaves; then `gymnasium.make("rlbridge/grid-v0")` in a fresh interpreter.
  add_test(NAME python_native_pip_install
           COMMAND ${RLBRIDGE_VENV_PYTHON} -m pytest -q -p no:cacheprovider ${test_dir}/native_pip_install)
  set_tests_properties(python_native_pip_install PROPERTIES LABELS "python;slow" TIMEOUT 1500
                       ENVIRONMENT "RLBRIDGE_SOURCE_DIR=${PROJECT_SOURCE_DIR};RLBRIDGE_SKBUILD_DIR=${CMAKE_BINARY_DIR}/skbuild;PYTHONDONTWRITEBYTECODE=1")
endif()
# The bridge between the RL-Glue and Gymnasium worlds (rlglue.gymnasium, rlglue.course,
# rlglue.serve), in the project venv (gymnasium, rlglue-andnp; RLBRIDGE_VENV_PYTHON): spaces and
# task specs, served Gymnasium environments, RLGlueEnv's check_env over `rlbridge serve-env
# half-cheetah`, course-style classes served and wrapped. Real processes, so "integration"; not
# "net", since the sanitizer runs need not repeat Python (about 1 min each on an idle machine).
set(bridge_env RLBRIDGE_REQUIRE_GYMNASIUM=1)
rlbridge_add_python_test(python_gymnasium_bridge ${RLBRIDGE_VENV_PYTHON} "python;integration"
  MODULES test_gymnasium_bridge.SpacesTest test_gymnasium_bridge.ServedEnvironmentTest
          test_gymnasium_bridge.RLGlueEnvTest test_gymnasium_bridge.ServeCommandTest
  ENV ${bridge_env})
rlbridge_add_python_test(python_course_bridge ${RLBRIDGE_VENV_PYTHON} "python;integration"
  MODULES test_course_bridge ENV ${bridge_env})
# Gymnasium's CartPole-v1 (Python) learned by `rlbridge serve-agent actor-critic` (C++) through
# `rlbridge core` driven by `rlbridge experiment` (C++): 200 episodes.
rlbridge_add_python_test(python_gymnasium_cart_pole_learning ${RLBRIDGE_VENV_PYTHON}
  "python;integration;learning" MODULES test_gymnasium_bridge.CartPoleThroughCoreTest
  ENV ${bridge_env})
