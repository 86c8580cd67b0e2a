#include "agents/q_learning.h"

#include "core/registry.h"

namespace rlbridge {

QLearning::QLearning() { MutableReported().Publish("td", "TD error of the last update", &td_); }

void QLearning::ExperimentStarted(const EnvironmentDescription<int, int>& description) {
  RequireTabularDimensions(description.state, description.action, "q-learning");
  actions_ = DiscreteActions::Describe(description.action, "q-learning");
  states_.Describe(description.state, actions_.count, "q-learning");
  discount_ = description.discount;
  q_.assign(static_cast<std::size_t>(states_.StateCount() * actions_.count), 0.0);
  td_ = 0;
}

const Action<int>& QLearning::Emit(int action_index) {
  action_.SetSingleValue(actions_.Value(action_index));
  return action_;
}

const Action<int>& QLearning::GetActionWhenLearning(const State<int>& state) {
  return Emit(selection_.Choose(Row(states_.Index(state)), rng()));
}

const Action<int>& QLearning::GetActionWhenNotLearning(const State<int>& state) {
  return Emit(GreedyIndex(Row(states_.Index(state))));
}

// δ = r + γ max_a' Q(s',a') - Q(s,a), with no bootstrap from a terminal s'; Q(s,a) += β δ.
void QLearning::Learn(const Sample<int, int>& sample) {
  double& q = Row(states_.Index(sample.previous_state))[actions_.Index(sample.action, "q-learning")];
  double next_value = 0;
  if (!sample.IsTerminal()) {
    const std::span<const double> next = Row(states_.Index(sample.current_state));
    next_value = next[GreedyIndex(next)];
  }
  td_ = sample.reward + discount_ * next_value - q;
  q += beta_ * td_;
}

}  // namespace rlbridge

RLBRIDGE_REGISTER_AGENT(rlbridge::QLearning, "q-learning", "tabular Q-learning, epsilon-greedy or Boltzmann (dotRL)");
