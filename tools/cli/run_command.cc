// `rlbridge run`: one agent on one environment, once or as several seeded runs, writing reports.
// The command only gathers settings (flags over an optional config file) and prints; the runs,
// reports and aggregates are core/runs and core/reporting.
#include <csignal>
#include <cstdint>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "core/config/run_settings.h"
#include "core/parameter.h"
#include "core/reporting/report_spec.h"
#include "core/runs/run_files.h"
#include "core/runs/run_series.h"
#include "tools/cli/command.h"
#include "tools/cli/output_folder.h"
#include "tools/cli/parameter_flags.h"
#include "tools/cli/plugins.h"
#include "tools/cli/progress.h"
#include "tools/cli/setting_flags.h"
#include "tools/cli/stderr_log.h"
#include "tools/cli/stop_signals.h"
#include "tools/plot/plot.h"

namespace rlbridge::cli {
namespace {


constexpr const char* kRunFooter = R"(Parameters: --agent.NAME VALUE, --env.NAME VALUE, --experiment.NAME VALUE (or NAME=VALUE),
  or --param PATH=VALUE; `rlbridge list` shows every parameter with its default and bounds.
  --episodes, --max-steps and --total-steps set experiment.episodes, .steps_per_episode, .total_steps.

Output: every run writes into a fresh folder runs/ENV-AGENT-YYYYmmdd-HHMMSS/ (printed at start), or into
  --out DIR; relative report files go inside it. A report file that already exists is never replaced:
  the run stops before it starts, naming the file, unless --overwrite.

Reports (--report, repeatable; default: file=episodes.csv,every=episode,columns=episode;episode_length;episode_return):
  spec     := item ("," item)*               file=PATH is required, the rest optional
  item     := file=PATH | every=TRIGGER | columns=COLUMN(;COLUMN)*
  TRIGGER  := episode | N-episodes | step | N-steps | experiment    (default: episode)
  COLUMN   := [SOURCE.]VALUE[:ACCUMULATOR]     SOURCE: experiment (default), agent, env
  ACCUMULATOR := current (default) | mean | sum | min | max | count   (over the samples since the last row)
  e.g. --report "file=td.csv,every=100-steps,columns=total_steps;reward:mean;agent.td:max"
  Experiment values: step, episode, total_steps, reward, episode_return, episode_length; agent and env
  values: see `rlbridge list`. Each row is flushed when written; a row per trigger, plus one at the end
  for a trailing partial window of steps or whole episodes.

Runs (--runs K): run k uses seed S+k-1 and writes NAME-k.csv for each report NAME.csv, K at a time on
  min(K, cores) threads; then NAME-aggregate.csv (n, mean, std, ci95 per column, row by row over the
  runs that have the row; 95 % Student-t interval) and NAME-aggregate.tex (booktabs, mean +- ci95).

Plots (--plot): each report NAME.csv with episode and episode_return columns is drawn as NAME.svg beside it
  (with --runs: NAME-aggregate.svg, the mean and its 95 % band); `rlbridge plot` draws other columns,
  formats and comparisons.

Config file (--config FILE, JSON; flags override it, --report replaces its reports):
  {"env": {"name": "grid", "grid_type": "cichosz-phd"}, "agent": {"name": "q-learning", "epsilon": 0.05},
   "experiment": {"episodes": 100, "steps_per_episode": 500, "seed": 7, "runs": 4},
   "reports": ["file=returns.csv,every=episode"]}

Remote components (--agent rlglue, --env rlglue) play the RL-Glue core toward one remote program: their
  host/port parameters are the core's address, where they listen, as `rlbridge core --host/--port`;
  accept_timeout (also --agent.accept-timeout) is `check --accept-timeout`; allow is `check --allow`
  (comma-separated here); a probe that closes or sends no handshake is skipped until accept_timeout.

Ctrl-C or SIGTERM stops between steps, keeps the rows written so far and exits 130 or 143.
Exit codes: 0 done, 1 a run failed, 2 bad input.)";

struct RunFlags : SettingFlags {
  std::string problem_type;
  bool plot = false;
  OutputFlags output;
  std::vector<std::string> plugins;
};

std::vector<ReportSpec> ReportSpecs(const RunSettings& settings) {
  if (settings.reports.empty()) return {DefaultReportSpec()};
  std::vector<ReportSpec> specs;
  for (const auto& text : settings.reports) {
    try {
      specs.push_back(ParseReportSpec(text));
    } catch (const ReportSpecError& e) {
      throw ReportSpecError("--report \"" + text + "\": " + e.what());
    }
  }
  return specs;
}

SeriesPlan PlanFrom(const RunSettings& settings) {
  if (settings.agent.empty()) throw std::invalid_argument("no agent: give --agent NAME or \"agent\" in --config");
  if (settings.environment.empty()) throw std::invalid_argument("no environment: give --env NAME or \"env\" in --config");
  return {settings.agent,    settings.environment, settings.parameters, settings.seed.value_or(0),
          settings.runs.value_or(1), 0,               ReportSpecs(settings)};
}

std::string Joined(const std::vector<std::filesystem::path>& files) {
  std::string text;
  for (const auto& file : files) text += (text.empty() ? "" : ", ") + file.string();
  return text.empty() ? "nothing" : text;
}

// --plot: the learning curve of each report (of its aggregate with several runs) beside it, labelled
// with the agent's name. A report of other values (no episode or episode_return column) is passed
// over; any other failure is one.
int PlotReports(const std::vector<std::filesystem::path>& reports, int runs, const std::string& agent) {
  int exit_code = 0;
  for (const auto& report : reports) {
    plot::PlotRequest request;
    request.series.push_back({runs == 1 ? report : AggregatePath(report, ".csv"), agent});
    request.output = std::filesystem::path(request.series.front().csv).replace_extension(".svg");
    // Drawn from the report just written, which the run already refused to replace without --overwrite.
    request.overwrite = true;
    try {
      plot::Plot(request);
      StderrLog().info("rlbridge run: plotted {}", request.output.string());
    } catch (const plot::MissingColumnError& e) {
      StderrLog().info("rlbridge run: not plotted, {}", e.what());
    } catch (const plot::PlotError& e) {
      std::cerr << "rlbridge run: --plot: " << e.what() << "\n";
      exit_code = kExitFailed;
    }
  }
  return exit_code;
}

int Run(const RunFlags& flags, const CLI::App& command) {
  std::optional<RunSeries> series;
  std::optional<ProgressDisplay> progress;
  std::optional<OutputFolder> folder;
  std::string destination;
  std::vector<std::filesystem::path> reports;
  int runs = 1;
  std::string agent;
  try {
    LoadPlugins(flags.plugins);
    RunSettings settings = SettingsFromFlags(flags, command);
    if (!flags.config_file.empty()) settings = Overlay(ReadRunSettingsFile(flags.config_file), settings);
    SeriesPlan plan = PlanFrom(settings);
    if (!flags.problem_type.empty()) plan.problem_type = ParseProblemType(flags.problem_type);
    folder = OutputFolder::Prepare(flags.output, plan.environment + "-" + plan.agent, plan.reports, plan.runs);
    destination = folder->Describe(plan.reports);
    for (const ReportSpec& report : plan.reports) reports.emplace_back(report.file);
    runs = plan.runs;
    agent = plan.agent;
    progress.emplace(plan.runs);
    series.emplace(std::move(plan),
                   [&](int run, const ExperimentRunner& experiment) { return progress->ObserverFor(run, experiment); });
  } catch (const std::exception& e) {  // unknown names, bad parameters, report specs, config files, clashes
    if (folder) folder->DiscardIfUnused();
    std::cerr << "rlbridge run: " << e.what() << "\n";
    return kExitBadInput;
  }
  StderrLog().info("rlbridge run: writing reports to {}", destination);

  InstallStopSignalHandlers();
  SeriesOutcome outcome;
  try {
    outcome = series->Run([] { return ReceivedStopSignal() != 0; });
  } catch (const std::exception& e) {  // a report that could not be aggregated
    progress->Finish();
    std::cerr << "rlbridge run: " << e.what() << "\n";
    return kExitFailed;
  }
  progress->Finish();

  if (const int signal_number = ReceivedStopSignal(); signal_number != 0) {
    std::cerr << "rlbridge run: stopped by " << (signal_number == SIGINT ? "SIGINT" : "SIGTERM")
              << "; wrote the rows complete so far to " << Joined(outcome.files) << "\n";
    return 128 + signal_number;
  }
  if (const std::string error = outcome.FirstError(); !error.empty()) {
    std::cerr << "rlbridge run: " << error << "; wrote " << Joined(outcome.files) << "\n";
    return kExitFailed;
  }
  StderrLog().info("wrote {}", Joined(outcome.files));
  return flags.plot ? PlotReports(reports, runs, agent) : 0;
}

void AddRunCommand(CLI::App& root, int& exit_code) {
  auto flags = std::make_shared<RunFlags>();
  CLI::App* command = root.add_subcommand("run", "run an agent on an environment and write reports");
  command->allow_extras();  // --agent.NAME VALUE and friends (parameter_flags.h)
  command->footer(std::string(kRunFooter) + "\n\n" + kPluginFooter);
  command->add_option("--env", flags->environment, "environment name (`rlbridge list`)");
  command->add_option("--agent", flags->agent, "agent name (`rlbridge list`)");
  command->add_option("--episodes", flags->episodes, "episodes per run; 0 = unlimited (experiment.episodes)");
  command->add_option("--max-steps", flags->max_steps, "step limit per episode; 0 = unlimited");
  command->add_option("--total-steps", flags->total_steps, "step limit per run; 0 = unlimited");
  command->add_option("--seed", flags->seed, "master seed (run k uses seed + k - 1; default 0)");
  command->add_option("--runs", flags->runs, "independent runs of this setting (default 1)")->check(CLI::PositiveNumber);
  command->add_option("--report", flags->reports, "report spec, repeatable (grammar below)");
  command->add_option("--config", flags->config_file, "JSON config file (schema below); flags override it");
  command->add_option("--param", flags->parameters, "parameter PATH=VALUE, repeatable (agent.epsilon=0.2)");
  command->add_option("--problem-type", flags->problem_type,
                      "int-int, double-int or double-double: which registration to pair when both names exist for "
                      "several (random, rlglue, actor-critic, acer); default: the one they share");
  command->add_flag("--plot", flags->plot, "draw each report's learning curve as NAME.svg beside it (see Plots)");
  AddOutputFlags(*command, flags->output);
  // A flag given twice takes its last value, so a command line can be extended to override itself.
  for (CLI::Option* option : command->get_options())
    if (option->get_name() != "--report" && option->get_name() != "--param")
      option->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  AddPluginFlag(*command, flags->plugins);  // after the loop: repeatable
  command->callback([flags, command, &exit_code] { exit_code = Run(*flags, *command); });
}

}  // namespace
}  // namespace rlbridge::cli

RLBRIDGE_COMMAND(rlbridge::cli::AddRunCommand);
