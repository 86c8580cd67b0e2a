// Tabular Q-learning (Watkins; dotRL's QLearningAgent, COMPONENTS.md §5.1) for discrete states and
// actions. Q is indexed by (value - min) of the described state and action ranges and starts at 0.
#pragma once

#include <vector>

#include "core/component.h"

namespace rlbridge {

class QLearning final : public Agent<int, int> {
 public:
  enum class ActionSelection { kEpsilonGreedy, kBoltzmann };

  QLearning();
  void ExperimentStarted(const EnvironmentDescription<int, int>& description) override;
  const Action<int>& GetActionWhenLearning(const State<int>& state) override;
  void Learn(const Sample<int, int>& sample) override;
  const Action<int>& GetActionWhenNotLearning(const State<int>& state) override;

  double Q(int state, int action) const { return q_[Index(state - state_min_, action - action_min_)]; }
  // The sum over the whole table (the golden traces' Σ Q).
  double SumOfQ() const;

 private:
  std::size_t Index(int state_index, int action_index) const {
    return static_cast<std::size_t>(state_index) * action_count_ + action_index;
  }
  int StateIndex(const State<int>& state) const;
  int GreedyActionIndex(int state_index) const;
  double MaxQ(int state_index) const;
  int BoltzmannActionIndex(int state_index);
  const Action<int>& Emit(int action_index);

  Parameter<double> beta_{this, "beta", 0.1, {0, 10}, "learning rate"};
  Choice<ActionSelection> action_selection_{this,
                                            "action_selection",
                                            ActionSelection::kEpsilonGreedy,
                                            {{"epsilon-greedy", ActionSelection::kEpsilonGreedy},
                                             {"boltzmann", ActionSelection::kBoltzmann}},
                                            "exploration while learning"};
  Parameter<double> epsilon_{this, "epsilon", 0.1, {0, 0.5}, "probability of a uniformly random action (epsilon-greedy)"};
  Parameter<double> temperature_{this, "temperature", 1, {0, {}}, "Boltzmann temperature; 0 = greedy"};

  std::vector<double> q_;
  int state_min_ = 0, state_count_ = 0, action_min_ = 0, action_count_ = 0;
  double discount_ = 1;
  double td_ = 0;
  Action<int> action_{0};
};

}  // namespace rlbridge
