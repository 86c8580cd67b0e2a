# rlbridge._native: the registry, environments, presenters and a native VectorEnv for Python
# (python/rlbridge wraps it as Gymnasium environments). nanobind, found through the Python that
# builds it: scikit-build-core's under SKBUILD, the project venv (RLBRIDGE_VENV_PYTHON) otherwise.
if(DEFINED SKBUILD)
  find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
elseif(EXISTS ${RLBRIDGE_VENV_PYTHON})
  set(Python_EXECUTABLE ${RLBRIDGE_VENV_PYTHON})
  find_package(Python 3.9 COMPONENTS Interpreter Development.Module)
  if(NOT Python_FOUND)
    message(STATUS "rlbridge._native: no Python development headers; the module is not built")
    return()
  endif()
else()
  message(STATUS "rlbridge._native: no venv at ${RLBRIDGE_PYTHON_VENV} (tools/setup/python-venv.sh); the module is not built")
  return()
endif()
execute_process(COMMAND ${Python_EXECUTABLE} -m nanobind --cmake_dir
                OUTPUT_VARIABLE nanobind_ROOT OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE no_nanobind)
if(no_nanobind)
  message(STATUS "rlbridge._native: ${Python_EXECUTABLE} has no nanobind; the module is not built")
  return()
endif()
find_package(nanobind CONFIG REQUIRED)

# The libraries go into a shared object, so their code must be position independent (Debian's
# default -fPIE is not enough for a shared library).
set_target_properties(rlbridge_core rlbridge_agent_tools rlbridge_runs rlbridge_reporting PROPERTIES POSITION_INDEPENDENT_CODE ON)
set_target_properties(rlbridge_environments rlbridge_agents rlbridge_presenters PROPERTIES POSITION_INDEPENDENT_CODE ON)

nanobind_add_module(_native NB_STATIC
  agent_bindings.cc
  module.cc
  native_agent.cc
  native_environment.cc
  native_vector_environment.cc
  registry_bindings.cc
)
# rlbridge_runs: rlbridge.run's RunSeries, the same runs and report files as `rlbridge run`.
target_link_libraries(_native PRIVATE rlbridge_runs rlbridge_environments rlbridge_presenters rlbridge_agents rlbridge_core)
# nanobind hides the module's own symbols; the rlbridge libraries linked in keep default visibility,
# so a plugin loaded later (rlbridge.load_plugin) binds to this module's one registry.
set_target_properties(_native PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python/rlbridge)
if(DEFINED SKBUILD)
  install(TARGETS _native LIBRARY DESTINATION rlbridge)
  # Gymnasium 1.x no longer reads the `gymnasium.envs` entry point group: this .pth file, run at
  # interpreter start, hooks the import of gymnasium so that rlbridge's ids are registered
  # (python/_rlbridge_gymnasium_hook.py) without importing rlbridge first.
  install(FILES ${PROJECT_SOURCE_DIR}/python/rlbridge-gymnasium.pth ${PROJECT_SOURCE_DIR}/python/_rlbridge_gymnasium_hook.py
          DESTINATION .)
endif()
