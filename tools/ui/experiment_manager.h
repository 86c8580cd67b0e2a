// The experiments `rlbridge ui` runs: each one from MakeExperiment on its own thread with its own
// stop_source, writing `rlbridge run`'s default report (core/reporting) into OUT/ID/episodes.csv,
// and publishing what the page shows through a LiveObserver: counters (atomics), the learning
// curve and the latest frame (under a mutex, touched once per episode / per frame only).
//
// The loop's cost when nobody watches: two relaxed atomic stores per step and, per episode, one
// point into a ring allocated at the start (no allocation while it runs). When someone watches,
// the observer also reads the steady clock every kStepsPerClockCheck steps and renders a frame
// at most every kFrameInterval.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/experiment_runner.h"
#include "core/reporting/curve_bins.h"
#include "core/runs/run_manifest.h"
#include "core/runs/sweep_runner.h"
#include "core/types.h"

namespace rlbridge::ui {

// Draws the experiment's environment (or, with `presentation`, the policy-presentation copy) as an
// SVG document; nullopt when it has no presenter. Called on the experiment's thread, between steps.
using FrameRenderer = std::function<std::optional<std::string>(const ExperimentRunner&, bool presentation)>;
// Makes one renderer per experiment, so a renderer may keep state (its presenter) without locks.
using FrameRendererFactory = std::function<FrameRenderer()>;
// Another observer for each experiment (as RunSeries's ObserverMaker), e.g. a test's allocation
// counter; called before the experiment's thread starts, the observer lives as long as it.
using ExtraObserverMaker = std::function<std::unique_ptr<ExperimentObserver>(const ExperimentRunner&)>;

struct ManagerLimits {
  std::size_t max_experiments = 16;  // held, running or finished
  std::size_t max_running = 8;
  std::size_t max_curve_bins = 512;  // per experiment; neighbours merge beyond (curve_bins.h)
};

enum class ExperimentStatus { kRunning, kCompleted, kStopped, kFailed };
std::string_view StatusName(ExperimentStatus status);  // "running", "completed", "stopped", "failed"

struct StartRequest {
  std::string agent;
  std::string environment;
  std::optional<ProblemType> problem_type;
  std::optional<std::uint64_t> seed;  // none: a random one in [0, 2^53), recorded (a page's number holds it)
  std::vector<std::pair<std::string, std::string>> parameters;  // ("agent.alpha", "0.1"), in order
};

// Thrown for a request the manager refuses; `kind` says which HTTP status fits.
class ManagerError : public std::runtime_error {
 public:
  enum class Kind { kBadRequest, kNotFound, kConflict };
  ManagerError(Kind kind, const std::string& message) : std::runtime_error(message), kind_(kind) {}
  Kind kind() const { return kind_; }

 private:
  Kind kind_;
};

// One experiment's state as the page sees it, copied out under its lock.
struct ExperimentView {
  std::string id;
  std::string agent;
  std::string environment;
  std::string problem_type;  // "int-int"
  ExperimentStatus status = ExperimentStatus::kRunning;
  std::string error;
  std::int64_t episode = 0;
  std::int64_t total_steps = 0;
  bool presenting = false;
  std::uint64_t seed = 0;  // the one used
  std::string rerun;       // the `rlbridge run` command that repeats the run as started
};

class ExperimentManager {
 public:
  static constexpr std::int64_t kStepsPerClockCheck = 64;
  static constexpr std::chrono::milliseconds kFrameInterval{100};

  // `out` is made on the first Start; experiment ID writes into out/ID/: the report and its run
  // record, manifest.json in `rlbridge sweep`'s format (run_manifest.h; `identity` names this
  // program there) with every change made while it ran. An existing report file there is refused
  // unless `overwrite`.
  ExperimentManager(std::filesystem::path out, bool overwrite, ManagerLimits limits = {},
                    FrameRendererFactory renderers = {}, ExtraObserverMaker extra_observer = {},
                    SweepIdentity identity = {});
  ~ExperimentManager();  // stops every experiment and waits for its thread
  ExperimentManager(const ExperimentManager&) = delete;
  ExperimentManager& operator=(const ExperimentManager&) = delete;

  // Builds the experiment and its report (the core's messages on bad names or parameters, as
  // ManagerError kBadRequest), then runs it on a new thread. Returns its id ("e1", "e2", ...): one
  // after the highest eN folder in `out` at the first start, so a server restarted on the same
  // folder never reuses an earlier server's id.
  std::string Start(const StartRequest& request);
  // RequestParameterChange: validated now (ParameterError's message as kBadRequest), applied
  // between two steps.
  void ChangeParameter(const std::string& id, const std::string& path, const std::string& value);
  // experiment.presentation_steps 1 (on) or 0 (off); frames then show the presentation copy.
  void Present(const std::string& id, bool on);
  // Asks the loop to stop between two steps and waits up to `wait` for it to end (so the report
  // is final when this returns true); a loop stuck in a step (a remote peer) keeps running a
  // little longer, and the server is not held up by it.
  bool Stop(const std::string& id, std::chrono::milliseconds wait = std::chrono::seconds(2));
  void SetWatched(const std::string& id, bool watched);
  // Takes a finished experiment off the list (its folder stays), making room for another;
  // ManagerError kConflict while it runs.
  void Close(const std::string& id);

  const ManagerLimits& limits() const { return limits_; }
  std::vector<ExperimentView> List() const;
  ExperimentView View(const std::string& id) const;  // ManagerError kNotFound for an unknown id
  std::filesystem::path ReportPath(const std::string& id) const;
  // A copy of the binned curve (x = episode, y = episode return), every episode ended so far.
  CurveBins Curve(const std::string& id) const;
  // How many episodes the curve holds: a cheap test for "has it changed".
  std::int64_t CurveEpisodes(const std::string& id) const;
  // The newest frame if it is newer than `seen` (a counter per experiment).
  std::optional<std::string> FrameNewerThan(const std::string& id, std::uint64_t& seen) const;

 private:
  struct Live;
  class LiveObserver;
  Live& Find(const std::string& id) const;

  std::filesystem::path out_;
  bool overwrite_;
  ManagerLimits limits_;
  FrameRendererFactory renderers_;
  ExtraObserverMaker extra_observer_;
  SweepIdentity identity_;
  mutable std::mutex mutex_;  // guards experiments_ (the list, not each experiment's state)
  std::vector<std::unique_ptr<Live>> experiments_;
  int next_id_ = 0;  // 0: not yet read from out_
};

}  // namespace rlbridge::ui
