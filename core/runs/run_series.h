// Several runs of one setting (agent, environment, parameters) with seeds master + k - 1, each
// writing its own report files, then the aggregate of each report across runs (aggregate.h).
// With one run the report files carry the names given and there is no aggregate.
//
//   RunSeries series({.agent = "q-learning", .environment = "grid", .seed = 7, .runs = 4,
//                     .reports = {ParseReportSpec("file=returns.csv")}});
//   SeriesOutcome outcome = series.Run();   // returns-1.csv .. returns-4.csv,
//                                           // returns-aggregate.csv, returns-aggregate.tex
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/experiment_observer.h"
#include "core/experiment_runner.h"
#include "core/reporting/report_spec.h"

namespace rlbridge {

struct SeriesPlan {
  std::string agent;
  std::string environment;
  std::vector<std::pair<std::string, std::string>> parameters;  // ("agent.epsilon", "0.2"), applied in order
  std::uint64_t seed = 0;
  int runs = 1;
  int threads = 0;  // 0: DefaultRunThreads(runs)
  std::vector<ReportSpec> reports;
  std::optional<ProblemType> problem_type = std::nullopt;  // ExperimentConfig::problem_type
  // Builds each run's experiment instead of MakeExperiment(agent, environment, config): for a
  // caller whose environment is not in the registry (a Python one, python/native/run_bindings.cc).
  // `agent` and `environment` then only name the setting.
  std::function<std::unique_ptr<ExperimentRunner>(ExperimentConfig config)> make_experiment = nullptr;
};

struct RunRecord {
  int run = 0;  // 1-based
  std::uint64_t seed = 0;
  RunResult result;
};

struct SeriesOutcome {
  std::vector<RunRecord> runs;               // the runs that started, by index
  std::vector<std::filesystem::path> files;  // every file written: per report, its runs then aggregates
  bool stopped = false;                      // a stop request cut a run or kept one from starting
  // The first failed run's error prefixed with "run k (seed s): ", or empty if none failed.
  std::string FirstError() const;
};

// Makes an observer of the caller's (a progress display) for run k, called on the run's thread
// just before it starts; it lives as long as that run.
using ObserverMaker = std::function<std::unique_ptr<ExperimentObserver>(int run, const ExperimentRunner&)>;

class RunSeries {
 public:
  // Builds run 1 at once, so an unknown component, a bad parameter, an unknown report column or an
  // unwritable report file throws here (the core's or the report's message) before any run starts.
  // Two reports with the same file throw ReportSpecError.
  explicit RunSeries(SeriesPlan plan, ObserverMaker make_observer = {});
  ~RunSeries();

  // Runs every run, `threads` at a time, then writes the aggregates of the runs that started.
  // `stop_requested` is polled after every step of every run (from the run threads, so it must be
  // thread-safe) and before each run starts; once true, runs stop between steps and their reports
  // end with the rows already complete. Throws AggregateError if a report cannot be aggregated.
  SeriesOutcome Run(const std::function<bool()>& stop_requested = {});

 private:
  struct PreparedRun;
  std::unique_ptr<PreparedRun> Prepare(int run) const;
  std::filesystem::path ReportPath(const ReportSpec& report, int run) const;

  SeriesPlan plan_;
  ObserverMaker make_observer_;
  std::unique_ptr<PreparedRun> first_run_;
};

}  // namespace rlbridge
