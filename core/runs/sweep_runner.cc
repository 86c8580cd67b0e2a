#include "core/runs/sweep_runner.h"

#include <algorithm>
#include <atomic>
#include <fstream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "core/experiment_runner.h"
#include "core/reporting/report_spec.h"
#include "core/runs/parallel_runs.h"
#include "core/runs/run_series.h"

namespace rlbridge {
namespace {

using json = nlohmann::ordered_json;

json PairsJson(const SweepParameters& parameters) {
  json pairs = json::array();
  for (const auto& [path, value] : parameters) pairs.push_back({path, value});
  return pairs;
}

SweepParameters PairsFrom(const json& pairs) {
  SweepParameters parameters;
  for (const auto& pair : pairs) parameters.emplace_back(pair.at(0).get<std::string>(), pair.at(1).get<std::string>());
  return parameters;
}

std::vector<ReportSpec> ReportsInto(const RunSettings& base, const std::filesystem::path& folder) {
  std::vector<ReportSpec> specs;
  if (base.reports.empty()) specs.push_back(DefaultReportSpec());
  for (const std::string& text : base.reports) specs.push_back(ParseReportSpec(text));
  for (ReportSpec& spec : specs)
    if (std::filesystem::path(spec.file).is_relative()) spec.file = (folder / spec.file).string();
  return specs;
}

RunManifest StartManifest(const SweepFile& sweep, const SweepRun& run, const SweepIdentity& identity) {
  RunManifest manifest;
  manifest.agent = sweep.base.agent;
  manifest.environment = sweep.base.environment;
  manifest.setting = run.setting;
  manifest.parameters = run.parameters;
  manifest.replicate = run.replicate;
  manifest.seed = run.seed;
  manifest.version = identity.version;
  manifest.commit = identity.commit;
  manifest.host = identity.host;
  manifest.start = UtcTimestamp();
  manifest.log = kRunLogFile;
  manifest.rerun = "rlbridge";
  for (const std::string& word : RunCommandLine(sweep.base, run, "OUT")) manifest.rerun += " " + ShellWord(word);
  return manifest;
}

// The run's last words: a line in its log, then the manifest (written last, by rename).
RunManifest EndRun(const SweepRun& run, const std::filesystem::path& folder, RunManifest manifest) {
  manifest.exit_status = manifest.status == "complete" ? 0 : manifest.status == "failed" ? 1 : 130;
  manifest.end = UtcTimestamp();
  {
    std::ofstream log(folder / kRunLogFile, std::ios::app);
    log << manifest.end << " " << run.folder.string() << " seed " << run.seed << ": " << manifest.status
        << (manifest.error.empty() ? "" : ": " + manifest.error) << "\n";
  }
  WriteManifest(folder, manifest);
  return manifest;
}

}  // namespace

RunManifest RunSweepRun(const SweepFile& sweep, std::size_t index, const std::filesystem::path& dir,
                        const SweepIdentity& identity, const std::function<bool()>& stop_requested) {
  const SweepRun& run = sweep.runs.at(index);
  const std::filesystem::path folder = dir / run.folder;
  // An earlier attempt's half files and failed manifest go; its log stays (a launcher may have noted
  // there where this attempt's output goes).
  std::filesystem::create_directories(folder);
  for (const auto& entry : std::filesystem::directory_iterator(folder))
    if (entry.path().filename() != kRunLogFile) std::filesystem::remove_all(entry.path());
  RunManifest manifest = StartManifest(sweep, run, identity);
  // Until the run ends its manifest says "running", so `rlbridge aggregate` over a sweep still being
  // written counts it as pending and reads none of its half-written reports.
  manifest.status = "running";
  WriteManifest(folder, manifest);
  try {
    RunSeries series({.agent = sweep.base.agent,
                      .environment = sweep.base.environment,
                      .parameters = run.parameters,
                      .seed = run.seed,
                      .runs = 1,
                      .threads = 1,
                      .reports = ReportsInto(sweep.base, folder)});
    const SeriesOutcome outcome = series.Run(stop_requested);
    manifest.error = outcome.FirstError();
    manifest.status = !manifest.error.empty() ? "failed" : outcome.stopped ? "stopped" : "complete";
  } catch (const std::exception& e) {  // bad parameters, unknown components, unwritable reports
    manifest.status = "failed";
    manifest.error = e.what();
  }
  return EndRun(run, folder, std::move(manifest));
}

RunManifest RecordRunEnd(const SweepFile& sweep, std::size_t index, const std::filesystem::path& dir,
                         const SweepIdentity& identity, const std::string& status, const std::string& error) {
  const SweepRun& run = sweep.runs.at(index);
  RunManifest manifest = StartManifest(sweep, run, identity);
  try {
    if (const auto started = ReadManifest(dir / run.folder)) manifest.start = started->start;
  } catch (const std::runtime_error&) {  // unreadable: the start time is then unknown, the end is what matters
  }
  manifest.status = status;
  manifest.error = error;
  return EndRun(run, dir / run.folder, std::move(manifest));
}

std::string SweepFileText(const SweepFile& sweep) {
  json runs = json::array();
  for (const SweepRun& run : sweep.runs)
    runs.push_back({{"folder", run.folder.generic_string()},
                    {"setting", run.setting},
                    {"varied", PairsJson(run.varied)},
                    {"parameters", PairsJson(run.parameters)},
                    {"replicate", run.replicate},
                    {"seed", run.seed}});
  const json document = {{"agent", sweep.base.agent},
                         {"env", sweep.base.environment},
                         {"parameters", PairsJson(sweep.base.parameters)},
                         {"reports", sweep.base.reports},
                         {"runs", runs}};
  return document.dump(1) + "\n";
}

void WriteSweepFile(const std::filesystem::path& dir, const SweepFile& sweep) {
  const std::filesystem::path temporary = dir / (std::string(kSweepFile) + ".tmp");
  {
    std::ofstream file(temporary, std::ios::binary | std::ios::trunc);
    file << SweepFileText(sweep);
    if (!file.flush()) throw std::runtime_error(temporary.string() + ": cannot write the sweep's plan");
  }
  std::filesystem::rename(temporary, dir / kSweepFile);
}

SweepFile ReadSweepFile(const std::filesystem::path& dir) {
  const std::filesystem::path path = dir / kSweepFile;
  std::ifstream file(path, std::ios::binary);
  if (!file) throw std::runtime_error(path.string() + ": no sweep plan here; is " + dir.string() + " a sweep folder?");
  std::stringstream text;
  text << file.rdbuf();
  try {
    const json d = json::parse(text.str());
    SweepFile sweep;
    sweep.base.agent = d.at("agent").get<std::string>();
    sweep.base.environment = d.at("env").get<std::string>();
    sweep.base.parameters = PairsFrom(d.at("parameters"));
    sweep.base.reports = d.at("reports").get<std::vector<std::string>>();
    for (const auto& r : d.at("runs")) {
      SweepRun run{r.at("setting").get<std::string>(), PairsFrom(r.at("varied")),
                   PairsFrom(r.at("parameters")),      r.at("replicate").get<int>(),
                   r.at("seed").get<std::uint64_t>(),  r.at("folder").get<std::string>()};
      if (run.folder.is_absolute() || run.folder.lexically_normal().string().starts_with(".."))
        throw std::runtime_error("run folder " + run.folder.string() + " is outside the sweep folder");
      sweep.runs.push_back(std::move(run));
    }
    return sweep;
  } catch (const json::exception& e) {
    throw std::runtime_error(path.string() + ": not a sweep plan (" + e.what() + ")");
  }
}

SweepBatch RunSweepRuns(const SweepFile& sweep, const std::filesystem::path& dir, std::span<const std::size_t> indices,
                        int jobs, const SweepIdentity& identity, const std::function<bool()>& stop_requested,
                        const RunFinished& finished, const SweepRunner& runner) {
  SweepBatch batch;
  std::vector<std::size_t> todo;
  for (const std::size_t index : indices) {
    if (index >= sweep.runs.size())
      throw std::out_of_range("run " + std::to_string(index) + " is not in the sweep (it has " +
                              std::to_string(sweep.runs.size()) + ")");
    if (RunIsComplete(dir / sweep.runs[index].folder))
      batch.skipped.push_back(index);
    else
      todo.push_back(index);
  }
  std::mutex mutex;
  std::atomic<bool> stopped{false};
  RunInParallel(static_cast<int>(todo.size()), std::max(jobs, 1), [&](int k) {
    const std::size_t index = todo[static_cast<std::size_t>(k - 1)];
    if (stop_requested && stop_requested()) {
      stopped = true;
      return;
    }
    const RunManifest manifest =
        runner ? runner(index) : RunSweepRun(sweep, index, dir, identity, stop_requested);
    {
      std::lock_guard lock(mutex);
      if (manifest.status == "complete")
        batch.completed.push_back(index);
      else if (manifest.status == "failed")
        batch.failed.push_back(index);
      else
        stopped = true;
    }
    if (finished) finished(index, manifest);
  });
  batch.stopped = stopped;
  std::sort(batch.completed.begin(), batch.completed.end());
  std::sort(batch.failed.begin(), batch.failed.end());
  return batch;
}

void CheckSweepSettings(const SweepFile& sweep) {
  std::string checked;
  for (const SweepRun& run : sweep.runs) {
    if (run.setting == checked) continue;  // a setting's runs are adjacent and differ only in seed
    checked = run.setting;
    ExperimentConfig config;
    config.parameters = run.parameters;
    try {
      MakeExperiment(sweep.base.agent, sweep.base.environment, std::move(config));
    } catch (const std::exception& e) {
      throw std::invalid_argument("setting " + run.setting + ": " + e.what());
    }
  }
}

std::vector<std::size_t> IncompleteRuns(const SweepFile& sweep, const std::filesystem::path& dir) {
  std::vector<std::size_t> incomplete;
  for (std::size_t i = 0; i < sweep.runs.size(); ++i)
    if (!RunIsComplete(dir / sweep.runs[i].folder)) incomplete.push_back(i);
  return incomplete;
}

}  // namespace rlbridge
