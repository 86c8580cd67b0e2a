#include "agents/sarsa.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "core/registry.h"

namespace rlbridge {

Sarsa::Sarsa() { MutableReported().Publish("td", "TD error of the last update", &td_); }

void Sarsa::ExperimentStarted(const EnvironmentDescription<int, int>& description) {
  if (description.state.Dimensionality() != 1 || description.action.Dimensionality() != 1)
    throw std::runtime_error("sarsa needs one state and one action dimension; the environment has " +
                             std::to_string(description.state.Dimensionality()) + " and " +
                             std::to_string(description.action.Dimensionality()));
  state_min_ = description.state.Min(0, "sarsa");
  state_count_ = description.state.Count(0, "sarsa");
  action_min_ = description.action.Min(0, "sarsa");
  action_count_ = description.action.Count(0, "sarsa");
  discount_ = description.discount;
  q_.assign(static_cast<std::size_t>(state_count_) * action_count_, 0.0);
  td_ = 0;
  next_action_pending_ = false;
}

// An action picked in Learn for the last state of a step-limited episode belongs to that state, not
// to the new start state (§8 #29).
void Sarsa::EpisodeStarted(const State<int>& /*state*/) {
  if (!carry_action_across_episodes_) next_action_pending_ = false;
}

int Sarsa::StateIndex(const State<int>& state) const {
  const int index = state.SingleValue() - state_min_;
  if (index < 0 || index >= state_count_)
    throw std::runtime_error("sarsa: state " + std::to_string(state.SingleValue()) +
                             " is outside the described range [" + std::to_string(state_min_) + ", " +
                             std::to_string(state_min_ + state_count_ - 1) + "]");
  return index;
}

// Ties go to the lowest index: a strict > scan from action 0, as in dotRL.
int Sarsa::GreedyActionIndex(int state_index) const {
  int best = 0;
  for (int a = 1; a < action_count_; ++a)
    if (q_[Index(state_index, a)] > q_[Index(state_index, best)]) best = a;
  return best;
}

// p(a) ∝ exp(Q(s,a) / T), sampled by one uniform draw against the cumulative sum. Subtracting the
// row's maximum leaves p unchanged and keeps exp from underflowing to 0/0 on long -1-per-step tasks.
int Sarsa::BoltzmannActionIndex(int state_index) {
  const double temperature = temperature_;
  if (temperature == 0) return GreedyActionIndex(state_index);
  const double max_q = q_[Index(state_index, GreedyActionIndex(state_index))];
  double total = 0;
  for (int a = 0; a < action_count_; ++a) total += std::exp((q_[Index(state_index, a)] - max_q) / temperature);
  const double u = rng().NextDouble();
  double cumulative = 0;
  for (int a = 0; a < action_count_; ++a) {
    cumulative += std::exp((q_[Index(state_index, a)] - max_q) / temperature) / total;
    if (u < cumulative) return a;
  }
  return 0;  // rounding left the sum just under u
}

// The learning policy, drawing in dotRL's order: ε-greedy takes one U, and one Next(n) if U < ε.
int Sarsa::BehaviourActionIndex(int state_index) {
  if (action_selection_ == ActionSelection::kBoltzmann) return BoltzmannActionIndex(state_index);
  if (rng().NextDouble() < epsilon_) return rng().NextInt(action_count_);
  return GreedyActionIndex(state_index);
}

const Action<int>& Sarsa::GetActionWhenLearning(const State<int>& state) {
  if (!next_action_pending_) next_action_.SetSingleValue(action_min_ + BehaviourActionIndex(StateIndex(state)));
  next_action_pending_ = false;
  return next_action_;
}

// Greedy, into its own buffer: the pending learning action stays as it was (§8 #30).
const Action<int>& Sarsa::GetActionWhenNotLearning(const State<int>& state) {
  presentation_action_.SetSingleValue(action_min_ + GreedyActionIndex(StateIndex(state)));
  return presentation_action_;
}

// δ = r + γ Q(s',a') - Q(s,a), with a' the behaviour policy's pick for s', kept as the next action
// taken; a terminal s' has value 0 and no a'. Then Q(s,a) += β δ.
void Sarsa::Learn(const Sample<int, int>& sample) {
  const std::size_t sa = Index(StateIndex(sample.previous_state), sample.action.SingleValue() - action_min_);
  double next_value = 0;
  next_action_pending_ = !sample.IsTerminal();
  if (next_action_pending_) {
    const int next_state = StateIndex(sample.current_state);
    const int next_action = BehaviourActionIndex(next_state);
    next_action_.SetSingleValue(action_min_ + next_action);
    next_value = q_[Index(next_state, next_action)];
  }
  td_ = sample.reward + discount_ * next_value - q_[sa];
  q_[sa] += beta_ * td_;
}

// Row by row, then the row sums: the order the golden traces summed in, so Σ Q compares to the
// last bit rather than to a rounding tolerance.
double Sarsa::SumOfQ() const {
  double total = 0;
  for (int s = 0; s < state_count_; ++s) {
    double row = 0;
    for (int a = 0; a < action_count_; ++a) row += q_[Index(s, a)];
    total += row;
  }
  return total;
}

}  // namespace rlbridge

RLBRIDGE_REGISTER_AGENT(rlbridge::Sarsa, "sarsa", "tabular SARSA, on-policy, epsilon-greedy or Boltzmann (dotRL)");
