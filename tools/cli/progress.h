// Progress of long runs on stderr, at most once a second: episodes done, steps per second and the
// mean return of the most recent episodes, summed over all runs of a series. A single updating line
// on a terminal, spdlog info lines otherwise. Nothing is printed for a run shorter than a second.
// The clock starts at the first step, so the wait for a remote peer (an rlglue proxy's accept) is
// not counted in the rate; an episode's last steps and the episode are counted together, and a
// display that printed anything prints one last line with the totals at Finish.
#pragma once

#include <chrono>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>

#include "core/experiment_observer.h"
#include "core/experiment_runner.h"

namespace rlbridge::cli {

class ProgressDisplay {
 public:
  using Clock = std::chrono::steady_clock;
  // `now` is the clock (a test's own).
  explicit ProgressDisplay(int runs, std::function<Clock::time_point()> now = &Clock::now);

  // An observer for one run, made before it starts; thread-safe to create and use from several run
  // threads at once. The first one reads the episode limit, to show "episodes 120/400".
  std::unique_ptr<ExperimentObserver> ObserverFor(const ExperimentRunner& experiment);
  // If a line was printed: one more with the totals, then the updating terminal line ends.
  void Finish();

  // A run took its first step: the first call starts the clock of the rate.
  void RunStepping();
  void AddSteps(std::int64_t steps);
  // The last `steps` of an episode and the episode itself, counted at once.
  void AddEpisode(std::int64_t steps, std::optional<double> episode_return);

 private:
  static constexpr std::size_t kRecentEpisodes = 100;

  void PrintIfDue();  // mutex_ held
  void Print(Clock::time_point now);  // mutex_ held

  std::mutex mutex_;
  const int runs_;
  std::int64_t total_episodes_ = -1;  // over all runs; -1 not known yet, 0 unlimited
  const bool terminal_;
  std::int64_t episodes_ = 0;
  std::int64_t steps_ = 0;
  std::deque<double> recent_returns_;
  std::function<Clock::time_point()> now_;
  bool stepping_ = false;
  Clock::time_point last_print_;
  std::int64_t steps_at_last_print_ = 0;
  std::int64_t episodes_at_last_print_ = 0;
  bool printed_ = false;
};

}  // namespace rlbridge::cli
