// Progress of runs on stderr, at most once a second, per run: episodes done, steps per second and
// the mean return of that run's most recent episodes. One run is a single updating line on a
// terminal (spdlog info lines otherwise); a series (--runs) gets one line per running run each
// second, "run 3: episodes ...", and each run's last line as it ends, so the mean of one run is
// never pooled with another's that has just started. The clock starts at a run's first step, so
// the wait for a remote peer (an rlglue proxy's accept) is not counted in the rate; an episode's
// last steps and the episode are counted together; every run that took a step prints a last
// line, a run shorter than a second included.
#pragma once

#include <chrono>
#include <cstdint>
#include <deque>
#include <functional>
#include <map>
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

  // An observer for run `run`, made before it starts; thread-safe to create and use from several
  // run threads at once. It reads the episode limit, to show "episodes 120/400".
  std::unique_ptr<ExperimentObserver> ObserverFor(int run, const ExperimentRunner& experiment);
  // The last line of every run that has not printed its own yet; the updating terminal line ends.
  void Finish();

  // Run `run` took its first step: its rate counts from here.
  void RunStepping(int run);
  void AddSteps(int run, std::int64_t steps);
  // The last `steps` of an episode and the episode itself, counted at once.
  void AddEpisode(int run, std::int64_t steps, std::optional<double> episode_return);
  // The run ended after `steps` more steps: its last line now.
  void RunEnded(int run, std::int64_t steps);

 private:
  static constexpr std::size_t kRecentEpisodes = 100;

  struct RunState {
    std::int64_t total_episodes = 0;  // 0 unlimited
    std::int64_t episodes = 0;
    std::int64_t steps = 0;
    std::deque<double> recent_returns;
    bool stepping = false;
    bool ended = false;
    bool printed = false;            // a line of this run is on stderr
    bool last_line_printed = false;
    Clock::time_point last_print;
    std::int64_t steps_at_last_print = 0;
    std::int64_t episodes_at_last_print = 0;
  };

  void PrintIfDue();  // mutex_ held
  void PrintLine(int run, RunState& state, Clock::time_point now);  // mutex_ held
  void PrintLast(int run, RunState& state, Clock::time_point now);  // mutex_ held

  std::mutex mutex_;
  const int runs_;
  const bool terminal_;
  std::function<Clock::time_point()> now_;
  std::map<int, RunState> states_;
  Clock::time_point last_print_;
  bool stepping_ = false;
  bool terminal_line_open_ = false;
};

}  // namespace rlbridge::cli
