// `rlbridge experiment`: an RL-Glue experiment program against any core. It prints each episode's
// return and steps and writes the same reports as `rlbridge run`, by publishing the native
// experiment's values (episode, episode_return, episode_length, total_steps, step, reward) and
// raising the same observer events for core/reporting's CSV reports.
//
// An episode is one RL_episode round trip unless a report needs per-step values (a step trigger
// or a per-step column): then RL_start and one RL_step per step.
#include <algorithm>
#include <csignal>
#include <cstdint>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include "codec/client/errors.h"
#include "codec/client/experiment.h"
#include "core/experiment_observer.h"
#include "core/experiment_runner.h"
#include "core/registry.h"
#include "core/reported_values.h"
#include "core/reporting/csv_report.h"
#include "core/reporting/report_spec.h"
#include "tools/cli/command.h"
#include "tools/cli/connection_flags.h"
#include "tools/cli/output_folder.h"
#include "tools/cli/parameter_flags.h"
#include "tools/cli/stderr_log.h"
#include "tools/cli/stop_signals.h"

namespace rlbridge::cli {
namespace {


constexpr const char* kExperimentFooter = R"(--host/--port: the address of the RL-Glue core, as RLGLUE_HOST/RLGLUE_PORT are for the reference programs;
  this command is a client of the core, so it connects there (`core` and `check` listen there).

Limits, as `rlbridge run`'s and with its defaults: --episodes, --max-steps (per episode) and --total-steps
  (over the run), also spelt --experiment.episodes, --experiment.steps_per_episode, --experiment.total_steps;
  0 = no limit. The other experiment.* parameters of `rlbridge list` need a native agent (`rlbridge run`).

Output: a fresh folder runs/experiment-YYYYmmdd-HHMMSS/ per run (printed at start), or --out DIR; relative
  report files go inside it, and an existing report is never replaced without --overwrite.
Reports (--report, repeatable; default: file=episodes.csv,every=episode,columns=episode;episode_length;episode_return)
  use the grammar of `rlbridge run --help`. Values: step, episode, total_steps, reward, episode_return,
  episode_length (the components are remote, so there are no agent. or env. values).

Ctrl-C or SIGTERM stops between episodes (between steps when stepping), keeps the rows written so far and
  exits 130 or 143; a second one ends the program at once.
Exit codes: 0 done, 1 no core or the session failed, 2 bad input.)";

// The experiment parameters this command takes, by their `rlbridge run` names.
constexpr std::string_view kEpisodes = "experiment.episodes";
constexpr std::string_view kStepsPerEpisode = "experiment.steps_per_episode";
constexpr std::string_view kTotalSteps = "experiment.total_steps";

struct ExperimentFlags {
  std::optional<std::int64_t> episodes;
  std::optional<std::int64_t> max_steps;
  std::optional<std::int64_t> total_steps;
  std::vector<std::string> reports;
  ConnectionFlags connection;
  OutputFlags output;
};

// The limits in force: `rlbridge run`'s defaults (the native experiment's parameters), then flags.
struct Limits {
  std::int64_t episodes = 0, max_steps = 0, total_steps = 0;
};

// A native experiment of any registered pair knows the defaults; reading them there keeps the two
// commands from drifting apart.
Limits RunDefaults() {
  Limits limits;
  const Registry& registry = Registry::Instance();
  for (const ComponentInfo& environment : registry.Environments()) {
    const auto agents = registry.Agents(environment.problem_type);
    if (agents.empty()) continue;
    for (const ParameterInfo& parameter : MakeExperiment(agents.front().name, environment.name, {.problem_type = environment.problem_type})->Parameters()) {
      if (parameter.path == kEpisodes) limits.episodes = std::stoll(parameter.default_value);
      if (parameter.path == kStepsPerEpisode) limits.max_steps = std::stoll(parameter.default_value);
      if (parameter.path == kTotalSteps) limits.total_steps = std::stoll(parameter.default_value);
    }
    break;
  }
  return limits;
}

std::int64_t NonNegative(const std::string& path, const std::string& text) {
  std::size_t used = 0;
  std::int64_t value = -1;
  try {
    value = std::stoll(text, &used);
  } catch (const std::exception&) {
  }
  if (used != text.size() || value < 0)
    throw std::invalid_argument(path + ": '" + text + "' is not a whole number >= 0");
  return value;
}

Limits LimitsFrom(const ExperimentFlags& flags, const CLI::App& command) {
  Limits limits = RunDefaults();
  std::vector<std::string> option_names;
  for (const CLI::Option* option : command.get_options())
    for (const auto& name : option->get_lnames()) option_names.push_back("--" + name);
  for (const auto& [path, value] : ParseParameterFlags(command.remaining(), option_names)) {
    if (path == kEpisodes) limits.episodes = NonNegative(path, value);
    else if (path == kStepsPerEpisode) limits.max_steps = NonNegative(path, value);
    else if (path == kTotalSteps) limits.total_steps = NonNegative(path, value);
    else if (path.starts_with("experiment."))
      throw std::invalid_argument("--" + path + ": `rlbridge experiment` takes experiment.episodes, "
                                  "experiment.steps_per_episode and experiment.total_steps; the others need a native "
                                  "agent, i.e. `rlbridge run`");
    else
      throw std::invalid_argument("--" + path + ": the agent and environment are remote programs; give their "
                                  "parameters to them (e.g. `rlbridge serve-agent NAME --NAME VALUE`)");
  }
  if (flags.episodes) limits.episodes = *flags.episodes;
  if (flags.max_steps) limits.max_steps = *flags.max_steps;
  if (flags.total_steps) limits.total_steps = *flags.total_steps;
  // RL_episode takes a 32-bit step limit (PROTOCOL.md §6).
  if (limits.max_steps >= (std::int64_t{1} << 30))
    throw std::invalid_argument("--max-steps " + std::to_string(limits.max_steps) + ": at most 2^30 - 1 per episode");
  return limits;
}

// The values the native experiment publishes, with the same names and cadences (experiment_runner.h).
struct EpisodeValues {
  std::int64_t episode = 0, step = 0, total_steps = 0;
  std::optional<double> reward, episode_return, episode_length;
  ReportedValues published;

  EpisodeValues() {
    auto count = [](const std::int64_t* value) {
      return [value]() -> std::optional<double> { return static_cast<double>(*value); };
    };
    published.Publish("step", "steps taken so far in the current episode", count(&step));
    published.Publish("episode", "number of the current episode, from 1", count(&episode), ValueCadence::kEpisode);
    published.Publish("total_steps", "steps taken in the whole run", count(&total_steps));
    published.Publish("reward", "reward of the last step", [this] { return reward; });
    published.Publish("episode_return", "sum of rewards of the last finished episode", [this] { return episode_return; },
                      ValueCadence::kEpisode);
    published.Publish("episode_length", "steps of the last finished episode", [this] { return episode_length; },
                      ValueCadence::kEpisode);
  }
};

// Whether any report reads a value between episode ends, which RL_episode cannot provide.
bool NeedsSteps(const std::vector<ReportSpec>& specs, const ReportedValues& values) {
  for (const ReportSpec& spec : specs) {
    if (spec.trigger.unit == TriggerSpec::Unit::kSteps) return true;
    for (const ColumnSpec& column : spec.columns) {
      const ReportedValue* value = values.Find(column.value);
      if (column.source == ReportSource::kExperiment && value && value->cadence == ValueCadence::kStep) return true;
    }
  }
  return false;
}

class ExperimentProgram {
 public:
  ExperimentProgram(const ExperimentFlags& flags, Limits limits, client::ConnectionOptions options)
      : flags_(flags), limits_(limits), experiment_(std::move(options)) {}

  // Makes the output folder and the reports (before connecting). Throws ReportSpecError or
  // std::invalid_argument for a bad report or one that would replace an existing file.
  void AddReports() {
    std::vector<ReportSpec> specs;
    if (flags_.reports.empty()) specs.push_back(DefaultReportSpec());
    for (const std::string& text : flags_.reports) {
      try {
        specs.push_back(ParseReportSpec(text));
      } catch (const ReportSpecError& error) {
        throw ReportSpecError("--report \"" + text + "\": " + error.what());
      }
    }
    folder_ = OutputFolder::Prepare(flags_.output, "experiment", specs, 1);
    destination_ = folder_->Describe(specs);
    try {
      const ReportSources sources{values_.published, no_values_, no_values_, "the remote agent",
                                  "the remote environment"};
      for (const ReportSpec& spec : specs) {
        reports_.push_back(std::make_unique<CsvReport>(spec, sources, spec.file));
        observers_.push_back(reports_.back().get());
      }
    } catch (...) {
      reports_.clear();
      folder_->DiscardIfUnused();
      throw;
    }
    stepping_ = NeedsSteps(specs, values_.published);
  }

  // The folder, or the report files when they are all absolute.
  const std::string& destination() const { return destination_; }

  void Run() {
    experiment_.Connect();
    const std::string task_spec = experiment_.Init();
    spdlog::info("experiment: task spec '{}'; {} episodes of at most {} steps{}, {}", task_spec,
                 limits_.episodes == 0 ? std::string("unlimited") : std::to_string(limits_.episodes),
                 limits_.max_steps == 0 ? std::string("unlimited") : std::to_string(limits_.max_steps),
                 limits_.total_steps == 0 ? std::string() : ", " + std::to_string(limits_.total_steps) + " in all",
                 stepping_ ? "step by step (a report needs per-step values)" : "one RL_episode each");
    Notify(&ExperimentObserver::ExperimentStarted);
    for (std::int64_t e = 1; (limits_.episodes == 0 || e <= limits_.episodes) && !TotalReached() &&
                             ReceivedStopSignal() == 0;
         ++e) {
      values_.episode = e;
      values_.step = 0;
      const bool finished = stepping_ ? StepEpisode() : WholeEpisode();
      if (!finished) break;  // stopped by a signal mid-episode: the episode has no end to report
      std::cout << "episode " << e << ": return " << *values_.episode_return << ", steps "
                << static_cast<std::int64_t>(*values_.episode_length) << std::endl;
      Notify(&ExperimentObserver::EpisodeEnded);
    }
    experiment_.Cleanup();
    Notify(&ExperimentObserver::ExperimentEnded);
    experiment_.Close();
  }

 private:
  void Notify(void (ExperimentObserver::*event)()) {
    for (ExperimentObserver* observer : observers_) (observer->*event)();
  }

  bool TotalReached() const { return limits_.total_steps > 0 && values_.total_steps >= limits_.total_steps; }

  // This episode's step limit: the per-episode one, cut to what the run has left; 0 = none.
  std::int64_t EpisodeLimit() const {
    if (limits_.total_steps == 0) return limits_.max_steps;
    const std::int64_t left = limits_.total_steps - values_.total_steps;
    return limits_.max_steps == 0 ? left : std::min(left, limits_.max_steps);
  }

  // RL_episode(n) takes at most n-1 env steps (PROTOCOL.md §6), so M steps is n = M + 1.
  bool WholeEpisode() {
    Notify(&ExperimentObserver::EpisodeStarted);
    const std::int64_t steps_allowed = EpisodeLimit();
    const auto limit = static_cast<std::uint32_t>(steps_allowed == 0 ? 0 : steps_allowed + 1);
    const bool terminal = experiment_.Episode(limit) == 1;
    // num_steps counts RL_start as 1 and every non-terminal step (PROTOCOL.md §6).
    const std::int32_t counted = experiment_.NumSteps();
    const std::int64_t steps = terminal ? counted : counted - 1;
    values_.step = steps;
    values_.total_steps += steps;
    values_.episode_return = experiment_.Return();
    values_.episode_length = static_cast<double>(steps);
    return true;
  }

  bool StepEpisode() {
    experiment_.Start();
    Notify(&ExperimentObserver::EpisodeStarted);
    const std::int64_t steps_allowed = EpisodeLimit();
    double episode_return = 0;
    for (;;) {
      if (ReceivedStopSignal() != 0) return false;
      const client::StepResult result = experiment_.Step();
      ++values_.step;
      ++values_.total_steps;
      values_.reward = result.reward;
      episode_return += result.reward;
      const bool end = result.terminal == 1 || (steps_allowed > 0 && values_.step >= steps_allowed);
      if (end) {
        values_.episode_return = episode_return;
        values_.episode_length = static_cast<double>(values_.step);
      }
      Notify(&ExperimentObserver::StepDone);
      if (end) return true;
    }
  }

  const ExperimentFlags& flags_;
  const Limits limits_;
  client::Experiment experiment_;
  EpisodeValues values_;
  ReportedValues no_values_;
  std::optional<OutputFolder> folder_;
  std::string destination_;
  std::vector<std::unique_ptr<CsvReport>> reports_;
  std::vector<ExperimentObserver*> observers_;
  bool stepping_ = false;
};

int RunExperiment(const ExperimentFlags& flags, const CLI::App& command) {
  std::optional<ExperimentProgram> program;
  client::ConnectionOptions options;
  try {
    const Limits limits = LimitsFrom(flags, command);
    options = ConnectionOptionsFrom(flags.connection);
    // A stop signal only records itself (stop_signals.h); this lets it end a wait for a reply that
    // never comes (a core stuck on its agent) instead of being noticed only after that reply.
    options.stop_requested = [] { return ReceivedStopSignal() != 0; };
    program.emplace(flags, limits, options);
    program->AddReports();
  } catch (const std::exception& error) {
    std::cerr << "rlbridge experiment: " << error.what() << "\n";
    return kExitBadInput;
  }
  StderrLog().info("rlbridge experiment: writing reports to {}", program->destination());
  InstallStopSignalHandlers();
  try {
    program->Run();
  } catch (const client::ClientError& error) {
    if (error.kind() != client::ErrorKind::kStopped) {
      if (error.kind() == client::ErrorKind::kConnectFailed) {
        std::cerr << "rlbridge experiment: cannot reach an RL-Glue core at " << options.Endpoint() << ": " << error.what() << "\n";
      } else {
        std::cerr << "rlbridge experiment: " << error.what() << "; rows written so far are kept\n";
      }
      return kExitFailed;
    }
    // Stopped inside a request whose reply never came: that episode has no end to report.
    spdlog::debug("rlbridge experiment: {}", error.what());
  } catch (const std::exception& error) {  // a report file that cannot be written
    std::cerr << "rlbridge experiment: " << error.what() << "\n";
    return kExitFailed;
  }
  if (const int signal_number = ReceivedStopSignal(); signal_number != 0) {
    std::cerr << "rlbridge experiment: stopped by " << (signal_number == SIGINT ? "SIGINT" : "SIGTERM")
              << "; kept the rows complete so far in " << program->destination() << "\n";
    return 128 + signal_number;
  }
  return 0;
}

void AddExperimentCommand(CLI::App& root, int& exit_code) {
  auto flags = std::make_shared<ExperimentFlags>();
  CLI::App* command = root.add_subcommand("experiment", "run an RL-Glue experiment program against a core");
  command->allow_extras();  // --experiment.episodes and the other two (parameter_flags.h)
  command->footer(kExperimentFooter);
  command->add_option("--episodes", flags->episodes, "episodes to run; 0 = until stopped (as `run`: default 2000)")
      ->check(CLI::NonNegativeNumber);
  command->add_option("--max-steps", flags->max_steps, "step limit per episode; 0 = none (as `run`: default 500)")
      ->check(CLI::NonNegativeNumber);
  command->add_option("--total-steps", flags->total_steps, "step limit over the run; 0 = none (default)")
      ->check(CLI::NonNegativeNumber);
  command->add_option("--report", flags->reports, "report spec, repeatable (grammar: `rlbridge run --help`)");
  AddOutputFlags(*command, flags->output);
  AddConnectionFlags(*command, flags->connection);
  command->callback([flags, command, &exit_code] { exit_code = RunExperiment(*flags, *command); });
}

}  // namespace
}  // namespace rlbridge::cli

RLBRIDGE_COMMAND(rlbridge::cli::AddExperimentCommand);
