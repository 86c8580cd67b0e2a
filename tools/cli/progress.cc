#include "tools/cli/progress.h"

#include <unistd.h>

#include <cstdio>
#include <numeric>
#include <string>

#include "tools/cli/stderr_log.h"

namespace rlbridge::cli {
namespace {

class RunProgress final : public ExperimentObserver {
 public:
  RunProgress(ProgressDisplay& display, int run, const ReportedValue* episode_return)
      : display_(display), run_(run), episode_return_(episode_return) {}

  // Steps are handed over in batches so the shared mutex is not taken on every step.
  void StepDone() override {
    if (!stepping_) {
      stepping_ = true;
      display_.RunStepping(run_);
    }
    if (++pending_steps_ == kBatch) {
      display_.AddSteps(run_, pending_steps_);
      pending_steps_ = 0;
    }
  }
  void EpisodeEnded() override {
    display_.AddEpisode(run_, pending_steps_, episode_return_ ? episode_return_->read() : std::nullopt);
    pending_steps_ = 0;
  }
  void ExperimentEnded() override {
    display_.RunEnded(run_, pending_steps_);
    pending_steps_ = 0;
  }

 private:
  static constexpr std::int64_t kBatch = 4096;

  ProgressDisplay& display_;
  const int run_;
  const ReportedValue* episode_return_;
  std::int64_t pending_steps_ = 0;
  bool stepping_ = false;
};

}  // namespace

ProgressDisplay::ProgressDisplay(int runs, std::function<Clock::time_point()> now)
    : runs_(runs), terminal_(isatty(STDERR_FILENO) == 1), now_(std::move(now)), last_print_(now_()) {}

std::unique_ptr<ExperimentObserver> ProgressDisplay::ObserverFor(int run, const ExperimentRunner& experiment) {
  std::int64_t total_episodes = 0;
  for (const ParameterInfo& info : experiment.Parameters())
    if (info.path == "experiment.episodes") total_episodes = std::stoll(info.value);
  {
    std::lock_guard lock(mutex_);
    states_[run].total_episodes = total_episodes;
  }
  const ReportedValues* values = experiment.Source("experiment");
  return std::make_unique<RunProgress>(*this, run, values ? values->Find("episode_return") : nullptr);
}

void ProgressDisplay::RunStepping(int run) {
  std::lock_guard lock(mutex_);
  RunState& state = states_[run];
  if (state.stepping) return;
  state.stepping = true;
  state.last_print = now_();
  state.steps_at_last_print = state.steps;
  if (!stepping_) {
    stepping_ = true;
    last_print_ = state.last_print;
  }
}

void ProgressDisplay::AddSteps(int run, std::int64_t steps) {
  std::lock_guard lock(mutex_);
  states_[run].steps += steps;
  PrintIfDue();
}

void ProgressDisplay::AddEpisode(int run, std::int64_t steps, std::optional<double> episode_return) {
  std::lock_guard lock(mutex_);
  RunState& state = states_[run];
  state.steps += steps;
  ++state.episodes;
  if (episode_return) {
    state.recent_returns.push_back(*episode_return);
    if (state.recent_returns.size() > kRecentEpisodes) state.recent_returns.pop_front();
  }
  PrintIfDue();
}

void ProgressDisplay::RunEnded(int run, std::int64_t steps) {
  std::lock_guard lock(mutex_);
  RunState& state = states_[run];
  state.steps += steps;
  state.ended = true;
  // One run's last line waits for Finish, where the updating terminal line ends.
  if (runs_ > 1) PrintLast(run, state, now_());
}

void ProgressDisplay::PrintIfDue() {
  if (!stepping_) return;
  const auto now = now_();
  if (now - last_print_ < std::chrono::seconds(1)) return;
  last_print_ = now;
  for (auto& [run, state] : states_)
    if (state.stepping && !state.ended) PrintLine(run, state, now);
}

void ProgressDisplay::PrintLast(int run, RunState& state, Clock::time_point now) {
  if (state.last_line_printed || !state.stepping) return;
  state.last_line_printed = true;
  // A run whose last line is still true (nothing done since) does not print it twice.
  if (state.printed && state.steps == state.steps_at_last_print && state.episodes == state.episodes_at_last_print)
    return;
  PrintLine(run, state, now);
}

void ProgressDisplay::PrintLine(int run, RunState& state, Clock::time_point now) {
  const double seconds = std::chrono::duration<double>(now - state.last_print).count();
  std::string line = (runs_ > 1 ? "run " + std::to_string(run) + ": " : std::string()) + "episodes " +
                     std::to_string(state.episodes);
  if (state.total_episodes > 0) line += "/" + std::to_string(state.total_episodes);
  if (seconds > 0) {
    char rate[64];
    std::snprintf(rate, sizeof rate, ", %.0f steps/s", static_cast<double>(state.steps - state.steps_at_last_print) / seconds);
    line += rate;
  }
  if (!state.recent_returns.empty()) {
    const double mean = std::accumulate(state.recent_returns.begin(), state.recent_returns.end(), 0.0) /
                        static_cast<double>(state.recent_returns.size());
    char text[96];
    std::snprintf(text, sizeof text, ", mean return of the last %zu episodes %.4g", state.recent_returns.size(), mean);
    line += text;
  }
  if (terminal_ && runs_ == 1) {
    std::fprintf(stderr, "\r%s\x1b[K", line.c_str());
    std::fflush(stderr);
    terminal_line_open_ = true;
  } else {
    StderrLog().info("{}", line);
  }
  state.printed = true;
  state.last_print = now;
  state.steps_at_last_print = state.steps;
  state.episodes_at_last_print = state.episodes;
}

void ProgressDisplay::Finish() {
  std::lock_guard lock(mutex_);
  const auto now = now_();
  for (auto& [run, state] : states_) PrintLast(run, state, now);
  if (terminal_line_open_) std::fputc('\n', stderr);
  terminal_line_open_ = false;
}

}  // namespace rlbridge::cli
