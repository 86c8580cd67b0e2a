#include "agents/sarsa.h"

#include "core/registry.h"

namespace rlbridge {

Sarsa::Sarsa() { MutableReported().Publish("td", "TD error of the last update", &td_); }

void Sarsa::ExperimentStarted(const EnvironmentDescription<int, int>& description) {
  RequireTabularDimensions(description.state, description.action, "sarsa");
  actions_ = DiscreteActions::Describe(description.action, "sarsa");
  states_.Describe(description.state, actions_.count, "sarsa");
  discount_ = description.discount;
  q_.assign(static_cast<std::size_t>(states_.StateCount() * actions_.count), 0.0);
  td_ = 0;
  next_action_pending_ = false;
}

// An action picked in Learn for the last state of a step-limited episode belongs to that state, not
// to the new start state (§8 #29).
void Sarsa::EpisodeStarted(const State<int>& /*state*/) {
  if (!carry_action_across_episodes_) next_action_pending_ = false;
}

const Action<int>& Sarsa::GetActionWhenLearning(const State<int>& state) {
  if (!next_action_pending_) next_action_.SetSingleValue(actions_.Value(selection_.Choose(Row(states_.Index(state)), rng())));
  next_action_pending_ = false;
  return next_action_;
}

// Greedy, into its own buffer: the pending learning action stays as it was (§8 #30).
const Action<int>& Sarsa::GetActionWhenNotLearning(const State<int>& state) {
  presentation_action_.SetSingleValue(actions_.Value(GreedyIndex(Row(states_.Index(state)))));
  return presentation_action_;
}

// δ = r + γ Q(s',a') - Q(s,a), with a' the behaviour policy's pick for s', kept as the next action
// taken; a terminal s' has value 0 and no a'. Then Q(s,a) += β δ.
void Sarsa::Learn(const Sample<int, int>& sample) {
  double& q = Row(states_.Index(sample.previous_state))[actions_.Index(sample.action, "sarsa")];
  double next_value = 0;
  next_action_pending_ = !sample.IsTerminal();
  if (next_action_pending_) {
    const std::span<const double> next = Row(states_.Index(sample.current_state));
    const int next_action = selection_.Choose(next, rng());
    next_action_.SetSingleValue(actions_.Value(next_action));
    next_value = next[next_action];
  }
  td_ = sample.reward + discount_ * next_value - q;
  q += beta_ * td_;
}

}  // namespace rlbridge

RLBRIDGE_REGISTER_AGENT(rlbridge::Sarsa, "sarsa", "tabular SARSA, on-policy, epsilon-greedy or Boltzmann (dotRL)");
