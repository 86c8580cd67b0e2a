// The experiment's events, in the order the loop raises them (COMPONENTS.md §2.8: within a step
// that closes an episode: EpisodeEnded, EpisodeStarted, then StepDone). Reporters, progress
// printers and live views implement this; the loop calls them on its own thread.
#pragma once

namespace rlbridge {

class ExperimentObserver {
 public:
  virtual ~ExperimentObserver() = default;
  virtual void ExperimentStarted() {}
  virtual void EpisodeStarted() {}
  virtual void StepDone() {}
  virtual void EpisodeEnded() {}
  virtual void ExperimentEnded() {}
};

}  // namespace rlbridge
