// Agents and environments (COMPONENTS.md §2.4), generic in the element types of states (S) and
// actions (A). The methods are the paper's, one to one, in the order the experiment calls them.
//
// Rules every component follows:
// * It is usable right after construction: anything built from parameters (a map, a table size) is
//   built in the constructor and rebuilt in ParametersChanged(), which the experiment calls after
//   applying parameters (dotRL's Grid only built its map there, §2.4).
// * It draws randomness only from rng(), the stream the experiment binds to it.
// * It returns actions and states by reference to buffers it owns and reuses: no allocation per step.
// * It reports a failure (a lost connection, a bad description) by throwing std::runtime_error with
//   a message a user can act on; the experiment ends the run with that message.
#pragma once

#include <memory>
#include <stdexcept>

#include "core/parameter.h"
#include "core/reported_values.h"
#include "core/rng.h"
#include "core/types.h"

namespace rlbridge {

class Component : public Parametrized {
 public:
  virtual ~Component() = default;
  virtual ProblemType GetProblemType() const = 0;
  // Called after parameter values were set (before the experiment starts, or between steps).
  virtual void ParametersChanged() {}

  void BindRng(Rng& rng) { rng_ = &rng; }
  Rng* BoundRng() const { return rng_; }
  const ReportedValues& Reported() const { return reported_; }

 protected:
  Rng& rng() const {
    if (!rng_) throw std::logic_error("component drew a random number before the experiment bound its stream");
    return *rng_;
  }
  // Publish named values in the constructor: MutableReported().Publish("td", "last TD error", &td_).
  ReportedValues& MutableReported() { return reported_; }

 private:
  Rng* rng_ = nullptr;
  ReportedValues reported_;
};

template <class S, class A>
class Agent : public Component {
 public:
  using StateType = S;
  using ActionType = A;
  static constexpr ProblemType kProblemType = ProblemTypeOf<S, A>();
  ProblemType GetProblemType() const final { return kProblemType; }

  virtual void ExperimentStarted(const EnvironmentDescription<S, A>& description) = 0;
  virtual void EpisodeStarted(const State<S>& /*state*/) {}
  virtual const Action<A>& GetActionWhenLearning(const State<S>& state) = 0;
  virtual void Learn(const Sample<S, A>& /*sample*/) {}
  virtual void EpisodeEnded() {}
  virtual void ExperimentEnded() {}
  // The policy shown by the presentation; it must not change what the agent has learned.
  virtual const Action<A>& GetActionWhenNotLearning(const State<S>& state) = 0;
};

template <class S, class A>
class Environment : public Component {
 public:
  using StateType = S;
  using ActionType = A;
  static constexpr ProblemType kProblemType = ProblemTypeOf<S, A>();
  ProblemType GetProblemType() const final { return kProblemType; }

  virtual EnvironmentDescription<S, A> Description() const = 0;
  // Must set the current state (dotRL's MountainCar, KimurasRobot and Pinball forgot, §8 #2).
  virtual void StartEpisode() = 0;
  // Returns the reward and updates the current state (terminal flag included).
  virtual double PerformAction(const Action<A>& action) = 0;
  virtual const State<S>& CurrentState() const { return current_state_; }
  // True after a step that cut the episode short without reaching a terminal state (Gymnasium's
  // `truncated`, e.g. a TimeLimit wrapper around a Python environment): the experiment then ends the
  // episode as it does at its own step limit. Native environments leave that to the experiment.
  virtual bool EpisodeTruncated() const { return false; }
  virtual void ExperimentEnded() {}
  // An independent copy for policy presentation: a fresh instance of the same registered class with
  // the same parameter values (dotRL's Clone, §2.1). Unregistered classes override it.
  virtual std::unique_ptr<Environment> Clone() const;

 protected:
  State<S> current_state_;
};

}  // namespace rlbridge
