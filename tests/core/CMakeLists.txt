# core/ tests: the loop, parameters, registry and the first components.
rlbridge_add_test(core_parameter_test SOURCES parameter_test.cc LIBS rlbridge_core LABELS unit)
rlbridge_add_test(core_rng_test SOURCES rng_test.cc LIBS rlbridge_core LABELS unit)
rlbridge_add_test(core_registry_test SOURCES registry_test.cc LIBS rlbridge_agents rlbridge_environments rlbridge_core LABELS unit)
rlbridge_add_test(core_experiment_test SOURCES experiment_test.cc LIBS rlbridge_agents rlbridge_environments rlbridge_core LABELS unit)
rlbridge_add_test(core_grid_test SOURCES grid_test.cc LIBS rlbridge_environments rlbridge_core LABELS unit)
rlbridge_add_test(core_q_learning_test SOURCES q_learning_test.cc LIBS rlbridge_agents rlbridge_environments rlbridge_core LABELS unit)
# Its own operator new counts allocations for the warm-step test.
rlbridge_add_test(sarsa_test SOURCES sarsa_test.cc LIBS rlbridge_agents rlbridge_environments rlbridge_core LABELS unit)
# Its own binary: it replaces the global operator new to count allocations.
rlbridge_add_test(core_allocation_test SOURCES allocation_test.cc LIBS rlbridge_agents rlbridge_environments rlbridge_core LABELS allocation)
# Reporting, multiple runs and the config file of `rlbridge run`.
rlbridge_add_test(core_reporting_test SOURCES reporting_test.cc LIBS rlbridge_reporting LABELS unit)
rlbridge_add_test(core_runs_test SOURCES runs_test.cc LIBS rlbridge_runs LABELS unit)
rlbridge_add_test(core_run_series_test SOURCES run_series_test.cc LIBS rlbridge_runs rlbridge_agents rlbridge_environments LABELS unit)
rlbridge_add_test(core_config_test SOURCES config_test.cc LIBS rlbridge_config LABELS unit)
# Sweeps: the product, seeds from the setting, manifests, resuming, the aggregate across settings.
rlbridge_add_test(core_sweep_test SOURCES sweep_test.cc LIBS rlbridge_sweep rlbridge_agents rlbridge_environments LABELS unit)
rlbridge_add_test(core_curve_bins_test SOURCES curve_bins_test.cc LIBS rlbridge_reporting LABELS unit)
target_compile_definitions(core_curve_bins_test PRIVATE
  CURVE_BINS_EXPECTED_CSV="${CMAKE_CURRENT_SOURCE_DIR}/data/curve_bins_expected.csv")
