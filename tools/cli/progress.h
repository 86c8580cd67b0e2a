// Progress of long runs on stderr, at most once a second: episodes done, steps per second and the
// mean return of the most recent episodes, summed over all runs of a series. A single updating line
// on a terminal, spdlog info lines otherwise. Nothing is printed for a run shorter than a second.
#pragma once

#include <chrono>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>

#include "core/experiment_observer.h"
#include "core/experiment_runner.h"

namespace rlbridge::cli {

class ProgressDisplay {
 public:
  explicit ProgressDisplay(int runs);

  // An observer for one run, made before it starts; thread-safe to create and use from several run
  // threads at once. The first one reads the episode limit, to show "episodes 120/400".
  std::unique_ptr<ExperimentObserver> ObserverFor(const ExperimentRunner& experiment);
  // Ends the updating terminal line, if one was printed.
  void Finish();

  void AddSteps(std::int64_t steps);
  void AddEpisode(std::optional<double> episode_return);

 private:
  using Clock = std::chrono::steady_clock;
  static constexpr std::size_t kRecentEpisodes = 100;

  void PrintIfDue();  // mutex_ held

  std::mutex mutex_;
  const int runs_;
  std::int64_t total_episodes_ = -1;  // over all runs; -1 not known yet, 0 unlimited
  const bool terminal_;
  std::int64_t episodes_ = 0;
  std::int64_t steps_ = 0;
  std::deque<double> recent_returns_;
  Clock::time_point last_print_ = Clock::now();
  std::int64_t steps_at_last_print_ = 0;
  bool printed_ = false;
};

}  // namespace rlbridge::cli
