# tests/package: plugins (core/plugin_loader.h, --plugin), the installed package (examples/ built
# against a temporary prefix) and the .deb. Label "package": run in the plain build only.

# The example plugin (examples/) built in this tree, alone in its folder (RLBRIDGE_PLUGIN_PATH test),
# and one small library per refusal the loader makes.
add_library(rlbridge_test_plugin_corridor MODULE
  ${PROJECT_SOURCE_DIR}/examples/corridor.cc ${PROJECT_SOURCE_DIR}/examples/right_walker.cc
  ${PROJECT_SOURCE_DIR}/examples/plugin.cc)
set_target_properties(rlbridge_test_plugin_corridor PROPERTIES OUTPUT_NAME corridor
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/plugins)
set(refused_plugins other_version no_stamp no_components clash missing_symbol)
# Not refused: an environment that throws or dies of a signal when asked (a sweep's runs in isolation).
set(other_plugins faulty)
set(plugin_definitions CORRIDOR_PLUGIN="$<TARGET_FILE:rlbridge_test_plugin_corridor>")
foreach(plugin corridor ${refused_plugins} ${other_plugins})
  if(NOT plugin STREQUAL corridor)
    add_library(rlbridge_test_plugin_${plugin} MODULE plugins/${plugin}.cc)
    string(TOUPPER ${plugin} upper)
    list(APPEND plugin_definitions ${upper}_PLUGIN="$<TARGET_FILE:rlbridge_test_plugin_${plugin}>")
  endif()
  target_link_libraries(rlbridge_test_plugin_${plugin} PRIVATE rlbridge_plugin)
endforeach()

# In-process: the test binary exports its symbols, as the rlbridge binary does.
rlbridge_add_test(package_plugin_loader_test SOURCES plugin_loader_test.cc
  LIBS rlbridge_core rlbridge_environments LABELS package)
set_target_properties(package_plugin_loader_test PROPERTIES ENABLE_EXPORTS ON)
target_compile_definitions(package_plugin_loader_test PRIVATE ${plugin_definitions})

# The real binary: list, run, serve over RL-Glue, refusals.
rlbridge_add_test(package_plugin_cli_test SOURCES plugin_cli_test.cc LIBS rlbridge_net_test_support rlbridge_ui_test_client
  LABELS package)
target_compile_definitions(package_plugin_cli_test PRIVATE ${plugin_definitions})
foreach(test package_plugin_loader_test package_plugin_cli_test)
  foreach(plugin corridor ${refused_plugins} ${other_plugins})
    add_dependencies(${test} rlbridge_test_plugin_${plugin})
  endforeach()
endforeach()
add_dependencies(package_plugin_cli_test rlbridge)

# The install and the .deb need the whole build (`cmake --install` installs every library).
add_test(NAME package_install_example_test
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_example_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
                 ${CMAKE_GENERATOR} ${CMAKE_CXX_COMPILER} "${CMAKE_CXX_COMPILER_LAUNCHER}")
add_test(NAME package_deb_test COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/deb_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_VERSION})
# Serial: installing the .deb puts an rlbridge package under /usr for a moment.
set_tests_properties(package_install_example_test package_deb_test PROPERTIES LABELS package RUN_SERIAL TRUE)
