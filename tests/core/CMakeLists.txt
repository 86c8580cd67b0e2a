# core/ tests: the loop, parameters, registry and the first components.
rlbridge_add_test(core_parameter_test SOURCES parameter_test.cc LIBS rlbridge_core LABELS unit)
rlbridge_add_test(core_rng_test SOURCES rng_test.cc LIBS rlbridge_core LABELS unit)
rlbridge_add_test(core_registry_test SOURCES registry_test.cc LIBS rlbridge_agents rlbridge_environments rlbridge_core LABELS unit)
rlbridge_add_test(core_experiment_test SOURCES experiment_test.cc LIBS rlbridge_agents rlbridge_environments rlbridge_core LABELS unit)
rlbridge_add_test(core_grid_test SOURCES grid_test.cc LIBS rlbridge_environments rlbridge_core LABELS unit)
rlbridge_add_test(core_q_learning_test SOURCES q_learning_test.cc LIBS rlbridge_agents rlbridge_environments rlbridge_core LABELS unit)
# Its own binary: it replaces the global operator new to count allocations.
rlbridge_add_test(core_allocation_test SOURCES allocation_test.cc LIBS rlbridge_agents rlbridge_environments rlbridge_core LABELS unit)
