// When a report writes a row (dotRL's ReportTrigger, COMPONENTS.md §2.8). The trigger counts the
// events it is shown itself, so it needs no reported value from the experiment.
#pragma once

#include <cstdint>
#include <string>

namespace rlbridge {

// What the user asked for: every N episodes, every N steps, or once at the end.
struct TriggerSpec {
  enum class Unit { kEpisodes, kSteps, kExperiment };
  Unit unit = Unit::kEpisodes;
  std::int64_t interval = 1;  // >= 1; 1 for kExperiment

  // The spelling a report spec accepts: "episode", "10-episodes", "step", "100-steps", "experiment".
  std::string Spelling() const;
  bool operator==(const TriggerSpec&) const = default;
};

class ReportTrigger {
 public:
  explicit ReportTrigger(TriggerSpec spec) : spec_(spec) {}

  // Each returns true when a row is due after that event. Counts are totals since the start, so
  // "every 10 episodes" fires after episodes 10, 20, ... (dotRL: EpisodeCount mod interval = 0).
  bool StepDone();
  bool EpisodeEnded();
  // At the end a row is due when the trigger's unit progressed since the last row: a trailing
  // window of whole episodes, or of steps, shorter than the interval (a run cut by Ctrl-C or by a
  // total-step limit keeps what it gathered), and always for kExperiment. A window already
  // written is never written twice.
  bool ExperimentEnded() const;
  void RowWritten();

  const TriggerSpec& spec() const { return spec_; }

 private:
  TriggerSpec spec_;
  std::int64_t steps_ = 0;
  std::int64_t episodes_ = 0;
  std::int64_t steps_since_row_ = 0;
  std::int64_t episodes_since_row_ = 0;
};

}  // namespace rlbridge
