# tools/: the rlbridge command line. It parses flags, wires objects and prints; no protocol logic.
# Each subcommand is one file in cli/ that registers itself (see cli/command.h).
add_executable(rlbridge
  cli/main.cc
  cli/decode_command.cc
  cli/list_command.cc
  cli/output_folder.cc
  cli/parameter_flags.cc
  cli/progress.cc
  cli/run_command.cc
  cli/setting_flags.cc
  cli/stderr_log.cc
  cli/stop_signals.cc
)
target_link_libraries(rlbridge PRIVATE rlbridge_codec CLI11::CLI11 spdlog::spdlog Threads::Threads)
# `rlbridge decode` falls back to a transcript in the shared reference folder.
target_compile_definitions(rlbridge PRIVATE RLBRIDGE_SHARED_DIR="${RLBRIDGE_SHARED_DIR}")
# `rlbridge run` and `rlbridge list`: the loop, reports, runs, config files and every component.
target_link_libraries(rlbridge PRIVATE rlbridge_runs rlbridge_config rlbridge_reporting rlbridge_agents
                                       rlbridge_environments rlbridge_core)
# `rlbridge bench`: the loopback floor and steps/s through the core, with codec/client peers.
# The proxy path's measurement lives in bench/ so tests can run it too.
add_subdirectory(bench)
target_sources(rlbridge PRIVATE cli/bench_command.cc cli/bench_loopback.cc cli/bench_session.cc)
target_link_libraries(rlbridge PRIVATE rlbridge_client rlbridge_net rlbridge_proxy_bench)
# `rlbridge serve-agent`, `serve-env` and `experiment`: native components and an experiment program
# as RL-Glue clients of any core.
target_sources(rlbridge PRIVATE cli/connection_flags.cc cli/serve_commands.cc cli/experiment_command.cc)
target_link_libraries(rlbridge PRIVATE rlbridge_proxies rlbridge_client rlbridge_reporting)
# `rlbridge core`: the RL-Glue core over codec/net (CoreServer).
target_sources(rlbridge PRIVATE cli/core_command.cc)
target_link_libraries(rlbridge PRIVATE rlbridge_net)
# `rlbridge check agent|environment|experiment`: the conformance batteries (proxies/conformance).
target_sources(rlbridge PRIVATE cli/check_command.cc)
target_link_libraries(rlbridge PRIVATE rlbridge_conformance)
# `rlbridge plot` and `rlbridge run --plot`: learning curves drawn by gnuplot (tools/plot).
add_subdirectory(plot)
target_sources(rlbridge PRIVATE cli/plot_command.cc)
target_link_libraries(rlbridge PRIVATE rlbridge_plot)
# Plugins (--plugin, RLBRIDGE_PLUGIN_PATH; tools/cli/plugins.h): the binary exports its symbols, so a
# plugin links only headers (rlbridge::plugin) and binds to this process's one registry.
target_sources(rlbridge PRIVATE cli/plugins.cc)
set_target_properties(rlbridge PROPERTIES ENABLE_EXPORTS ON)
# `rlbridge present`: the environments' presenters (cairo) draw the policy's episodes as frames.
target_sources(rlbridge PRIVATE cli/present_command.cc)
target_link_libraries(rlbridge PRIVATE rlbridge_presenters)
# `rlbridge ui`: the experiment window as a web page (tools/ui, API.md).
add_subdirectory(ui)
target_sources(rlbridge PRIVATE cli/ui_command.cc)
target_link_libraries(rlbridge PRIVATE rlbridge_ui)  # frames: rlbridge_presenters, linked above
# `rlbridge sweep`, `sweep-task` and `aggregate`: settings x seeds here or on Slurm (core/runs/sweep_*).
# The manifests name the version and commit `rlbridge --version` prints (core/version.h, build_commit.h).
target_sources(rlbridge PRIVATE cli/sweep_command.cc cli/sweep_child.cc cli/slurm_launcher.cc cli/aggregate_command.cc)
target_link_libraries(rlbridge PRIVATE rlbridge_sweep)
