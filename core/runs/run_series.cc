#include "core/runs/run_series.h"

#include <algorithm>
#include <mutex>
#include <set>
#include <stop_token>

#include "core/reporting/csv_report.h"
#include "core/runs/aggregate.h"
#include "core/runs/parallel_runs.h"
#include "core/runs/run_files.h"

namespace rlbridge {
namespace {

// Turns the caller's stop predicate into the run's stop token, checked on the loop thread.
class StopPoller final : public ExperimentObserver {
 public:
  StopPoller(const std::function<bool()>& stop_requested, std::stop_source& source)
      : stop_requested_(stop_requested), source_(source) {}
  void StepDone() override {
    if (stop_requested_ && stop_requested_()) source_.request_stop();
  }

 private:
  const std::function<bool()>& stop_requested_;
  std::stop_source& source_;
};

const ReportedValues& RequireSource(const ExperimentRunner& experiment, std::string_view name) {
  const ReportedValues* values = experiment.Source(name);
  if (!values) throw std::logic_error("experiment publishes no source '" + std::string(name) + "'");
  return *values;
}

}  // namespace

struct RunSeries::PreparedRun {
  int run = 0;
  std::uint64_t seed = 0;
  std::unique_ptr<ExperimentRunner> experiment;
  std::vector<std::unique_ptr<CsvReport>> reports;
  std::unique_ptr<ExperimentObserver> caller_observer;
};

std::string SeriesOutcome::FirstError() const {
  for (const RunRecord& record : runs)
    if (record.result.outcome == RunResult::Outcome::kFailed)
      return "run " + std::to_string(record.run) + " (seed " + std::to_string(record.seed) + "): " + record.result.error;
  return {};
}

RunSeries::RunSeries(SeriesPlan plan, ObserverMaker make_observer)
    : plan_(std::move(plan)), make_observer_(std::move(make_observer)) {
  if (plan_.runs < 1) throw std::invalid_argument("runs must be at least 1, not " + std::to_string(plan_.runs));
  std::set<std::filesystem::path> files;
  for (const ReportSpec& report : plan_.reports)
    if (!files.insert(std::filesystem::path(report.file).lexically_normal()).second)
      throw ReportSpecError("two reports write " + report.file + "; give each report its own file=");
  first_run_ = Prepare(1);
}

RunSeries::~RunSeries() = default;

std::filesystem::path RunSeries::ReportPath(const ReportSpec& report, int run) const {
  return plan_.runs == 1 ? std::filesystem::path(report.file) : PerRunPath(report.file, run);
}

std::unique_ptr<RunSeries::PreparedRun> RunSeries::Prepare(int run) const {
  auto prepared = std::make_unique<PreparedRun>();
  prepared->run = run;
  prepared->seed = RunSeed(plan_.seed, run);
  ExperimentConfig config;
  config.seed = prepared->seed;
  config.parameters = plan_.parameters;
  config.problem_type = plan_.problem_type;
  prepared->experiment = plan_.make_experiment ? plan_.make_experiment(std::move(config))
                                               : MakeExperiment(plan_.agent, plan_.environment, std::move(config));
  const ExperimentRunner& experiment = *prepared->experiment;
  const ReportSources sources{RequireSource(experiment, "experiment"), RequireSource(experiment, "agent"),
                              RequireSource(experiment, "environment"), experiment.AgentName(),
                              experiment.EnvironmentName()};
  for (const ReportSpec& report : plan_.reports)
    prepared->reports.push_back(std::make_unique<CsvReport>(report, sources, ReportPath(report, run)));
  return prepared;
}

SeriesOutcome RunSeries::Run(const std::function<bool()>& stop_requested) {
  std::stop_source stop;
  std::mutex mutex;
  SeriesOutcome outcome;
  std::vector<int> started;

  const auto run_one = [&](int run) {
    // Run 1 always runs (its files exist since the constructor); a stop makes it end at once.
    if (run > 1 && (stop.stop_requested() || (stop_requested && stop_requested()))) return;
    std::unique_ptr<PreparedRun> prepared;
    try {
      prepared = run == 1 ? std::move(first_run_) : Prepare(run);
    } catch (const std::exception& e) {  // run 1 was built fine, so this is rare: a file that cannot be created
      std::lock_guard lock(mutex);
      outcome.runs.push_back({run, RunSeed(plan_.seed, run), {RunResult::Outcome::kFailed, e.what(), 0, 0}});
      return;
    }
    {
      std::lock_guard lock(mutex);
      started.push_back(run);
    }
    if (make_observer_) prepared->caller_observer = make_observer_(run, *prepared->experiment);
    StopPoller poller(stop_requested, stop);
    std::vector<ExperimentObserver*> observers;
    for (auto& report : prepared->reports) observers.push_back(report.get());
    if (prepared->caller_observer) observers.push_back(prepared->caller_observer.get());
    observers.push_back(&poller);
    RunResult result;
    try {
      result = prepared->experiment->Run(observers, stop.get_token());
    } catch (const std::exception& e) {  // an observer (a report that could not write) threw
      result.outcome = RunResult::Outcome::kFailed;
      result.error = e.what();
    }
    std::lock_guard lock(mutex);
    outcome.runs.push_back({run, prepared->seed, std::move(result)});
  };
  RunInParallel(plan_.runs, plan_.threads > 0 ? plan_.threads : DefaultRunThreads(plan_.runs), run_one);

  std::sort(started.begin(), started.end());
  std::sort(outcome.runs.begin(), outcome.runs.end(), [](const auto& a, const auto& b) { return a.run < b.run; });
  outcome.stopped = static_cast<int>(started.size()) < plan_.runs ||
                    std::any_of(outcome.runs.begin(), outcome.runs.end(), [](const RunRecord& record) {
                      return record.result.outcome == RunResult::Outcome::kStopped;
                    });
  for (const ReportSpec& report : plan_.reports) {
    std::vector<CsvTable> tables;
    for (int run : started) {
      outcome.files.push_back(ReportPath(report, run));
      if (plan_.runs > 1) tables.push_back(ReadCsvTable(outcome.files.back()));
    }
    if (plan_.runs == 1 || tables.empty()) continue;
    const Aggregate aggregate = AggregateTables(tables);
    outcome.files.push_back(AggregatePath(report.file, ".csv"));
    WriteAggregateCsv(aggregate, outcome.files.back());
    outcome.files.push_back(AggregatePath(report.file, ".tex"));
    WriteAggregateLatex(aggregate, outcome.files.back());
  }
  return outcome;
}

}  // namespace rlbridge
