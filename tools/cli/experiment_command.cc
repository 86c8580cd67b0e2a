// `rlbridge experiment`: an RL-Glue experiment program against any core. It prints each episode's
// return and steps and writes the same reports as `rlbridge run`, by publishing the native
// experiment's values (episode, episode_return, episode_length, total_steps, step, reward) and
// raising the same observer events for core/reporting's CSV reports.
//
// An episode is one RL_episode round trip unless a report needs per-step values (a step trigger
// or a per-step column): then RL_start and one RL_step per step.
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
#include "core/reported_values.h"
#include "core/reporting/csv_report.h"
#include "core/reporting/report_spec.h"
#include "tools/cli/command.h"
#include "tools/cli/connection_flags.h"
#include "tools/cli/stop_signals.h"

namespace rlbridge::cli {
namespace {

constexpr int kExitBadInput = 2;
constexpr int kExitFailed = 1;

constexpr const char* kExperimentFooter = R"(Reports (--report, repeatable; default: file=episodes.csv,every=episode,columns=episode;episode_length;episode_return)
  use the grammar of `rlbridge run --help`. Values: step, episode, total_steps, reward, episode_return,
  episode_length (the components are remote, so there are no agent. or env. values).
  --max-steps M: at most M steps per episode, as `rlbridge run --max-steps`; 0 = no limit.

Ctrl-C or SIGTERM stops between episodes (between steps when stepping), keeps the rows written so far.
Exit codes: 0 done, 1 no core or the session failed, 2 bad input.)";

struct ExperimentFlags {
  std::int64_t episodes = 10;
  std::uint32_t max_steps = 0;
  std::vector<std::string> reports;
  ConnectionFlags connection;
};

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
  ExperimentProgram(const ExperimentFlags& flags, client::ConnectionOptions options)
      : flags_(flags), experiment_(std::move(options)) {}

  // Throws ReportSpecError / std::runtime_error for a bad report (before connecting).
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
    const ReportSources sources{values_.published, no_values_, no_values_, "the remote agent", "the remote environment"};
    for (const ReportSpec& spec : specs) {
      reports_.push_back(std::make_unique<CsvReport>(spec, sources, spec.file));
      observers_.push_back(reports_.back().get());
    }
    stepping_ = NeedsSteps(specs, values_.published);
  }

  void Run() {
    experiment_.Connect();
    const std::string task_spec = experiment_.Init();
    spdlog::info("experiment: task spec '{}'; {} episodes, {}", task_spec, flags_.episodes,
                 stepping_ ? "step by step (a report needs per-step values)" : "one RL_episode each");
    Notify(&ExperimentObserver::ExperimentStarted);
    for (std::int64_t e = 1; (flags_.episodes == 0 || e <= flags_.episodes) && ReceivedStopSignal() == 0; ++e) {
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

  // RL_episode(n) takes at most n-1 env steps (PROTOCOL.md §6), so M steps is n = M + 1.
  bool WholeEpisode() {
    Notify(&ExperimentObserver::EpisodeStarted);
    const std::uint32_t limit = flags_.max_steps == 0 ? 0 : flags_.max_steps + 1;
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
    double episode_return = 0;
    for (;;) {
      if (ReceivedStopSignal() != 0) return false;
      const client::StepResult result = experiment_.Step();
      ++values_.step;
      ++values_.total_steps;
      values_.reward = result.reward;
      episode_return += result.reward;
      const bool end = result.terminal == 1 || (flags_.max_steps > 0 && values_.step >= flags_.max_steps);
      if (end) {
        values_.episode_return = episode_return;
        values_.episode_length = static_cast<double>(values_.step);
      }
      Notify(&ExperimentObserver::StepDone);
      if (end) return true;
    }
  }

  const ExperimentFlags& flags_;
  client::Experiment experiment_;
  EpisodeValues values_;
  ReportedValues no_values_;
  std::vector<std::unique_ptr<CsvReport>> reports_;
  std::vector<ExperimentObserver*> observers_;
  bool stepping_ = false;
};

int RunExperiment(const ExperimentFlags& flags) {
  std::optional<ExperimentProgram> program;
  client::ConnectionOptions options;
  try {
    options = ConnectionOptionsFrom(flags.connection);
    program.emplace(flags, options);
    program->AddReports();
  } catch (const std::exception& error) {
    std::cerr << "rlbridge experiment: " << error.what() << "\n";
    return kExitBadInput;
  }
  InstallStopSignalHandlers();
  try {
    program->Run();
  } catch (const client::ClientError& error) {
    if (error.kind() == client::ErrorKind::kConnectFailed) {
      std::cerr << "rlbridge experiment: cannot reach an RL-Glue core at " << options.Endpoint() << ": " << error.what() << "\n";
    } else {
      std::cerr << "rlbridge experiment: " << error.what() << "; rows written so far are kept\n";
    }
    return kExitFailed;
  } catch (const std::exception& error) {  // a report file that cannot be written
    std::cerr << "rlbridge experiment: " << error.what() << "\n";
    return kExitFailed;
  }
  if (const int signal_number = ReceivedStopSignal(); signal_number != 0) {
    std::cerr << "rlbridge experiment: stopped by " << (signal_number == SIGINT ? "SIGINT" : "SIGTERM") << "\n";
    return 128 + signal_number;
  }
  return 0;
}

void AddExperimentCommand(CLI::App& root, int& exit_code) {
  auto flags = std::make_shared<ExperimentFlags>();
  CLI::App* command = root.add_subcommand("experiment", "run an RL-Glue experiment program against a core");
  command->footer(kExperimentFooter);
  command->add_option("--episodes", flags->episodes, "episodes to run; 0 = until stopped (default 10)")
      ->check(CLI::NonNegativeNumber);
  command->add_option("--max-steps", flags->max_steps, "step limit per episode; 0 = none (default)")
      ->check(CLI::Range(0u, 1u << 30));
  command->add_option("--report", flags->reports, "report spec, repeatable (grammar: `rlbridge run --help`)");
  AddConnectionFlags(*command, flags->connection);
  command->callback([flags, &exit_code] { exit_code = RunExperiment(*flags); });
}

}  // namespace
}  // namespace rlbridge::cli

RLBRIDGE_COMMAND(rlbridge::cli::AddExperimentCommand);
