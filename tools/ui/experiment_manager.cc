#include "tools/ui/experiment_manager.h"

#include <algorithm>
#include <random>
#include <stop_token>
#include <thread>

#include <spdlog/spdlog.h>

#include "core/experiment_observer.h"
#include "core/parameter.h"
#include "core/reporting/csv_report.h"
#include "core/reporting/report_spec.h"

namespace rlbridge::ui {
namespace {

// A seed a user can type back: below 2^53, so the page's numbers hold it exactly.
std::uint64_t RandomSeed() {
  std::random_device device;
  const std::uint64_t bits = (std::uint64_t{device()} << 32) ^ device();
  return bits & ((std::uint64_t{1} << 53) - 1);
}

// The manifest's words for how a run ended, as `rlbridge sweep` writes them.
void RecordEnd(RunManifest& manifest, ExperimentStatus status, const std::string& error) {
  manifest.status = status == ExperimentStatus::kCompleted ? "complete" : status == ExperimentStatus::kStopped ? "stopped" : "failed";
  manifest.exit_status = status == ExperimentStatus::kCompleted ? 0 : status == ExperimentStatus::kStopped ? 130 : 1;
  manifest.error = error;
  manifest.end = UtcTimestamp();
}

// Best effort once the run is under way: a record that cannot be written is logged, the run goes on.
void WriteRecord(const std::filesystem::path& folder, const RunManifest& manifest, const std::string& id) {
  try {
    WriteManifest(folder, manifest);
  } catch (const std::exception& e) {
    spdlog::warn("rlbridge ui: {}: {}", id, e.what());
  }
}

// One past the highest N among out's eN folders (1 when there are none or out does not exist).
int FirstFreeId(const std::filesystem::path& out) {
  int highest = 0;
  std::error_code error;
  for (std::filesystem::directory_iterator entry(out, error), end; !error && entry != end; entry.increment(error)) {
    const std::string name = entry->path().filename().string();
    if (name.size() < 2 || name.size() > 10 || name[0] != 'e' || name.find_first_not_of("0123456789", 1) != std::string::npos)
      continue;
    highest = std::max(highest, std::stoi(name.substr(1)));
  }
  return highest + 1;
}

}  // namespace

std::string_view StatusName(ExperimentStatus status) {
  switch (status) {
    case ExperimentStatus::kRunning: return "running";
    case ExperimentStatus::kCompleted: return "completed";
    case ExperimentStatus::kStopped: return "stopped";
    case ExperimentStatus::kFailed: return "failed";
  }
  return "failed";
}

struct ExperimentManager::Live {
  std::string id;
  std::string agent;
  std::string environment;
  std::string problem_type;
  std::filesystem::path report_path;
  std::filesystem::path folder;
  std::uint64_t seed = 0;
  std::unique_ptr<ExperimentRunner> runner;
  std::unique_ptr<CsvReport> report;
  FrameRenderer renderer;
  std::unique_ptr<LiveObserver> observer;
  std::unique_ptr<ExperimentObserver> extra_observer;
  std::stop_source stop;

  // Written by the loop thread, read by the server's.
  std::atomic<ExperimentStatus> status{ExperimentStatus::kRunning};
  std::atomic<std::int64_t> episode{0};
  std::atomic<std::int64_t> total_steps{0};
  std::atomic<bool> watched{false};
  std::atomic<bool> presenting{false};

  mutable std::mutex mutex;  // guards the rest
  std::string error;
  RunManifest manifest;  // the run record, written again on each change and at the end
  std::optional<CurveBins> curve;  // made at the start, so adding a point never allocates
  std::string frame;
  std::uint64_t frame_number = 0;
  std::condition_variable ended;  // notified once status leaves kRunning

  std::jthread thread;  // last: joined before the rest goes away
};

// The experiment's observer for the page, on the loop thread.
class ExperimentManager::LiveObserver final : public ExperimentObserver {
 public:
  LiveObserver(Live& live, const FrameRenderer& renderer)
      : live_(live),
        renderer_(renderer),
        episode_(live.runner->Source("experiment")->Find("episode")),
        episode_return_(live.runner->Source("experiment")->Find("episode_return")) {}

  void EpisodeStarted() override {
    if (const auto episode = episode_->read()) live_.episode.store(static_cast<std::int64_t>(*episode), std::memory_order_relaxed);
  }

  void StepDone() override {
    ++steps_;
    live_.total_steps.store(steps_, std::memory_order_relaxed);
    if (steps_ % kStepsPerClockCheck != 0 || !renderer_ || !live_.watched.load(std::memory_order_relaxed)) return;
    const auto now = std::chrono::steady_clock::now();
    if (now - last_frame_ < kFrameInterval) return;
    last_frame_ = now;
    RenderFrame();
  }

  void EpisodeEnded() override {
    const auto episode = episode_->read();
    const auto episode_return = episode_return_->read();
    if (!episode || !episode_return) return;
    std::lock_guard lock(live_.mutex);
    live_.curve->Add(*episode, *episode_return);
  }

  void RenderFrame() {
    if (!renderer_) return;
    std::optional<std::string> svg = renderer_(*live_.runner, live_.presenting.load(std::memory_order_relaxed));
    if (!svg) return;
    std::lock_guard lock(live_.mutex);
    live_.frame = std::move(*svg);
    ++live_.frame_number;
  }

 private:
  Live& live_;
  const FrameRenderer& renderer_;
  const ReportedValue* episode_;
  const ReportedValue* episode_return_;
  std::int64_t steps_ = 0;
  std::chrono::steady_clock::time_point last_frame_{};
};

ExperimentManager::ExperimentManager(std::filesystem::path out, bool overwrite, ManagerLimits limits,
                                     FrameRendererFactory renderers, ExtraObserverMaker extra_observer,
                                     SweepIdentity identity)
    : out_(std::move(out)),
      overwrite_(overwrite),
      limits_(limits),
      renderers_(std::move(renderers)),
      extra_observer_(std::move(extra_observer)),
      identity_(std::move(identity)) {}

ExperimentManager::~ExperimentManager() {
  std::lock_guard lock(mutex_);
  for (auto& live : experiments_) live->stop.request_stop();
  for (auto& live : experiments_)
    if (live->thread.joinable()) live->thread.join();
}

std::string ExperimentManager::Start(const StartRequest& request) {
  std::lock_guard lock(mutex_);
  std::size_t running = 0;
  for (const auto& live : experiments_) running += live->status.load() == ExperimentStatus::kRunning;
  if (experiments_.size() >= limits_.max_experiments)
    throw ManagerError(ManagerError::Kind::kConflict,
                       "already " + std::to_string(experiments_.size()) + " experiments (limit " +
                           std::to_string(limits_.max_experiments) + "); close a finished one for more");
  if (running >= limits_.max_running)
    throw ManagerError(ManagerError::Kind::kConflict, std::to_string(running) + " experiments running (limit " +
                                                           std::to_string(limits_.max_running) +
                                                           "); stop one or wait for one to finish");

  if (next_id_ == 0) next_id_ = FirstFreeId(out_);
  auto live = std::make_unique<Live>();
  live->id = "e" + std::to_string(next_id_);
  live->seed = request.seed.value_or(RandomSeed());
  try {
    live->runner = MakeExperiment(request.agent, request.environment,
                                  {.seed = live->seed, .parameters = request.parameters, .problem_type = request.problem_type});
  } catch (const std::invalid_argument& e) {  // ParameterError too
    throw ManagerError(ManagerError::Kind::kBadRequest, e.what());
  }
  live->agent = live->runner->AgentName();
  live->environment = live->runner->EnvironmentName();
  live->problem_type = live->runner->GetProblemType().FlagName();

  const ReportSpec spec = DefaultReportSpec();
  const std::filesystem::path folder = out_ / live->id;
  live->folder = folder;
  live->report_path = folder / spec.file;
  if (!overwrite_ && std::filesystem::exists(live->report_path))
    throw ManagerError(ManagerError::Kind::kConflict, live->report_path.string() +
                                                          " exists; start rlbridge ui with another --out or --overwrite");
  std::error_code error;
  std::filesystem::create_directories(folder, error);
  if (error) throw ManagerError(ManagerError::Kind::kConflict, "cannot make " + folder.string() + ": " + error.message());
  const ExperimentRunner& runner = *live->runner;
  const ReportSources sources{*runner.Source("experiment"), *runner.Source("agent"), *runner.Source("environment"),
                              runner.AgentName(), runner.EnvironmentName()};
  try {
    live->report = std::make_unique<CsvReport>(spec, sources, live->report_path);
  } catch (const std::exception& e) {
    throw ManagerError(ManagerError::Kind::kConflict, e.what());
  }
  RunManifest& manifest = live->manifest;
  manifest.status = "running";
  manifest.exit_status = 0;
  manifest.agent = live->agent;
  manifest.environment = live->environment;
  manifest.parameters = request.parameters;
  manifest.seed = live->seed;
  manifest.version = identity_.version;
  manifest.commit = identity_.commit;
  manifest.host = identity_.host;
  manifest.start = UtcTimestamp();
  // The same agent, environment, parameters and seed: `rlbridge run` writes the same report.
  manifest.rerun = "rlbridge run --agent " + ShellWord(live->agent) + " --env " + ShellWord(live->environment);
  if (request.problem_type) manifest.rerun += " --problem-type " + ShellWord(live->problem_type);
  for (const auto& [path, value] : request.parameters) manifest.rerun += " --param " + ShellWord(path + "=" + value);
  manifest.rerun += " --seed " + std::to_string(live->seed) + " --out " + ShellWord((folder / "rerun").string());
  try {
    WriteManifest(folder, manifest);
  } catch (const std::exception& e) {
    throw ManagerError(ManagerError::Kind::kConflict, e.what());
  }
  if (renderers_) live->renderer = renderers_();
  live->curve.emplace(limits_.max_curve_bins);
  live->observer = std::make_unique<LiveObserver>(*live, live->renderer);
  if (extra_observer_) live->extra_observer = extra_observer_(*live->runner);

  Live& started = *live;
  live->thread = std::jthread([&started] {
    std::vector<ExperimentObserver*> observers{started.report.get(), started.observer.get()};
    if (started.extra_observer) observers.push_back(started.extra_observer.get());
    RunResult result;
    try {
      result = started.runner->Run(observers, started.stop.get_token());
    } catch (const std::exception& e) {  // an observer's error: the report could not be written
      result.outcome = RunResult::Outcome::kFailed;
      result.error = e.what();
    }
    // The last state stays on the card of a finished run (a page that opens later sees it too).
    if (result.outcome != RunResult::Outcome::kFailed) {
      try {
        started.observer->RenderFrame();
      } catch (const std::exception& e) {
        spdlog::warn("rlbridge ui: {}: no last frame: {}", started.id, e.what());
      }
    }
    {
      const ExperimentStatus status = result.outcome == RunResult::Outcome::kCompleted ? ExperimentStatus::kCompleted
                                      : result.outcome == RunResult::Outcome::kStopped ? ExperimentStatus::kStopped
                                                                                       : ExperimentStatus::kFailed;
      std::lock_guard lock(started.mutex);
      started.error = result.error;
      RecordEnd(started.manifest, status, result.error);
      WriteRecord(started.folder, started.manifest, started.id);
      started.status.store(status);
    }
    started.ended.notify_all();
    if (result.outcome == RunResult::Outcome::kFailed) spdlog::warn("rlbridge ui: {} failed: {}", started.id, result.error);
  });
  ++next_id_;
  experiments_.push_back(std::move(live));
  return started.id;
}

ExperimentManager::Live& ExperimentManager::Find(const std::string& id) const {
  std::lock_guard lock(mutex_);
  for (const auto& live : experiments_)
    if (live->id == id) return *live;
  throw ManagerError(ManagerError::Kind::kNotFound, "no experiment '" + id + "'");
}

void ExperimentManager::ChangeParameter(const std::string& id, const std::string& path, const std::string& value) {
  Live& live = Find(id);
  if (live.status.load() != ExperimentStatus::kRunning)
    throw ManagerError(ManagerError::Kind::kConflict,
                       "experiment " + id + " is " + std::string(StatusName(live.status.load())) + "; parameters change only while it runs");
  try {
    live.runner->RequestParameterChange(path, value);
  } catch (const std::invalid_argument& e) {
    throw ManagerError(ManagerError::Kind::kBadRequest, e.what());
  }
  std::lock_guard lock(live.mutex);
  live.manifest.changes.push_back({live.total_steps.load(std::memory_order_relaxed), live.episode.load(std::memory_order_relaxed),
                                   path, value, UtcTimestamp()});
  WriteRecord(live.folder, live.manifest, live.id);
}

void ExperimentManager::Present(const std::string& id, bool on) {
  ChangeParameter(id, "experiment.presentation_steps", on ? "1" : "0");
  Find(id).presenting.store(on);
}

bool ExperimentManager::Stop(const std::string& id, std::chrono::milliseconds wait) {
  Live& live = Find(id);
  live.stop.request_stop();
  std::unique_lock lock(live.mutex);
  return live.ended.wait_for(lock, wait, [&] { return live.status.load() != ExperimentStatus::kRunning; });
}

void ExperimentManager::Close(const std::string& id) {
  std::unique_ptr<Live> closed;
  {
    std::lock_guard lock(mutex_);
    const auto found = std::find_if(experiments_.begin(), experiments_.end(), [&](const auto& live) { return live->id == id; });
    if (found == experiments_.end()) throw ManagerError(ManagerError::Kind::kNotFound, "no experiment '" + id + "'");
    if ((*found)->status.load() == ExperimentStatus::kRunning)
      throw ManagerError(ManagerError::Kind::kConflict, "experiment " + id + " is running; stop it before closing it");
    closed = std::move(*found);
    experiments_.erase(found);
  }
  // Its thread has ended (the status left kRunning as its last act); joined here, outside the lock.
}

void ExperimentManager::SetWatched(const std::string& id, bool watched) { Find(id).watched.store(watched); }

std::vector<ExperimentView> ExperimentManager::List() const {
  std::vector<std::string> ids;
  {
    std::lock_guard lock(mutex_);
    for (const auto& live : experiments_) ids.push_back(live->id);
  }
  std::vector<ExperimentView> views;
  for (const auto& id : ids) views.push_back(View(id));
  return views;
}

ExperimentView ExperimentManager::View(const std::string& id) const {
  const Live& live = Find(id);
  ExperimentView view{live.id,
                      live.agent,
                      live.environment,
                      live.problem_type,
                      live.status.load(),
                      {},
                      live.episode.load(std::memory_order_relaxed),
                      live.total_steps.load(std::memory_order_relaxed),
                      live.presenting.load(),
                      live.seed,
                      {}};
  std::lock_guard lock(live.mutex);
  view.error = live.error;
  view.rerun = live.manifest.rerun;
  return view;
}

std::filesystem::path ExperimentManager::ReportPath(const std::string& id) const { return Find(id).report_path; }

CurveBins ExperimentManager::Curve(const std::string& id) const {
  const Live& live = Find(id);
  std::lock_guard lock(live.mutex);
  return *live.curve;
}

std::int64_t ExperimentManager::CurveEpisodes(const std::string& id) const {
  const Live& live = Find(id);
  std::lock_guard lock(live.mutex);
  return live.curve->points();
}

std::optional<std::string> ExperimentManager::FrameNewerThan(const std::string& id, std::uint64_t& seen) const {
  const Live& live = Find(id);
  std::lock_guard lock(live.mutex);
  if (live.frame_number == seen) return std::nullopt;
  seen = live.frame_number;
  return live.frame;
}

}  // namespace rlbridge::ui
