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
  RunProgress(ProgressDisplay& display, const ReportedValue* episode_return)
      : display_(display), episode_return_(episode_return) {}

  // Steps are handed over in batches so the shared mutex is not taken on every step.
  void StepDone() override {
    if (!stepping_) {
      stepping_ = true;
      display_.RunStepping();
    }
    if (++pending_steps_ == kBatch) Flush();
  }
  void EpisodeEnded() override {
    display_.AddEpisode(pending_steps_, episode_return_ ? episode_return_->read() : std::nullopt);
    pending_steps_ = 0;
  }
  void ExperimentEnded() override { Flush(); }

 private:
  static constexpr std::int64_t kBatch = 4096;
  void Flush() {
    if (pending_steps_ == 0) return;
    display_.AddSteps(pending_steps_);
    pending_steps_ = 0;
  }

  ProgressDisplay& display_;
  const ReportedValue* episode_return_;
  std::int64_t pending_steps_ = 0;
  bool stepping_ = false;
};

}  // namespace

ProgressDisplay::ProgressDisplay(int runs, std::function<Clock::time_point()> now)
    : runs_(runs), terminal_(isatty(STDERR_FILENO) == 1), now_(std::move(now)), last_print_(now_()) {}

void ProgressDisplay::RunStepping() {
  std::lock_guard lock(mutex_);
  if (stepping_) return;
  stepping_ = true;
  last_print_ = now_();
  steps_at_last_print_ = steps_;
}

std::unique_ptr<ExperimentObserver> ProgressDisplay::ObserverFor(const ExperimentRunner& experiment) {
  {
    std::lock_guard lock(mutex_);
    if (total_episodes_ < 0) {
      total_episodes_ = 0;
      for (const ParameterInfo& info : experiment.Parameters())
        if (info.path == "experiment.episodes") total_episodes_ = std::stoll(info.value) * runs_;
    }
  }
  const ReportedValues* values = experiment.Source("experiment");
  return std::make_unique<RunProgress>(*this, values ? values->Find("episode_return") : nullptr);
}

void ProgressDisplay::AddSteps(std::int64_t steps) {
  std::lock_guard lock(mutex_);
  steps_ += steps;
  PrintIfDue();
}

void ProgressDisplay::AddEpisode(std::int64_t steps, std::optional<double> episode_return) {
  std::lock_guard lock(mutex_);
  steps_ += steps;
  ++episodes_;
  if (episode_return) {
    recent_returns_.push_back(*episode_return);
    if (recent_returns_.size() > kRecentEpisodes) recent_returns_.pop_front();
  }
  PrintIfDue();
}

void ProgressDisplay::PrintIfDue() {
  if (!stepping_) return;
  const auto now = now_();
  if (now - last_print_ < std::chrono::seconds(1)) return;
  Print(now);
}

void ProgressDisplay::Print(Clock::time_point now) {
  const double seconds = std::chrono::duration<double>(now - last_print_).count();
  std::string line = "episodes " + std::to_string(episodes_);
  if (total_episodes_ > 0) line += "/" + std::to_string(total_episodes_);
  if (seconds > 0) {
    char rate[64];
    std::snprintf(rate, sizeof rate, ", %.0f steps/s", static_cast<double>(steps_ - steps_at_last_print_) / seconds);
    line += rate;
  }
  if (!recent_returns_.empty()) {
    const double mean = std::accumulate(recent_returns_.begin(), recent_returns_.end(), 0.0) /
                        static_cast<double>(recent_returns_.size());
    char text[96];
    std::snprintf(text, sizeof text, ", mean return of the last %zu episodes %.4g", recent_returns_.size(), mean);
    line += text;
  }
  if (terminal_) {
    std::fprintf(stderr, "\r%s\x1b[K", line.c_str());
    std::fflush(stderr);
  } else {
    StderrLog().info("{}", line);
  }
  printed_ = true;
  last_print_ = now;
  steps_at_last_print_ = steps_;
  episodes_at_last_print_ = episodes_;
}

void ProgressDisplay::Finish() {
  std::lock_guard lock(mutex_);
  if (printed_ && (steps_ != steps_at_last_print_ || episodes_ != episodes_at_last_print_)) Print(now_());
  if (terminal_ && printed_) std::fputc('\n', stderr);
  printed_ = false;
}

}  // namespace rlbridge::cli
