#include "agents/q_learning.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "core/registry.h"

namespace rlbridge {

QLearning::QLearning() { MutableReported().Publish("td", "TD error of the last update", &td_); }

void QLearning::ExperimentStarted(const EnvironmentDescription<int, int>& description) {
  if (description.state.Dimensionality() != 1 || description.action.Dimensionality() != 1)
    throw std::runtime_error("q-learning needs one state and one action dimension; the environment has " +
                             std::to_string(description.state.Dimensionality()) + " and " +
                             std::to_string(description.action.Dimensionality()));
  state_min_ = description.state.Min(0, "q-learning");
  state_count_ = description.state.Count(0, "q-learning");
  action_min_ = description.action.Min(0, "q-learning");
  action_count_ = description.action.Count(0, "q-learning");
  discount_ = description.discount;
  q_.assign(static_cast<std::size_t>(state_count_) * action_count_, 0.0);
  td_ = 0;
}

int QLearning::StateIndex(const State<int>& state) const {
  const int index = state.SingleValue() - state_min_;
  if (index < 0 || index >= state_count_)
    throw std::runtime_error("q-learning: state " + std::to_string(state.SingleValue()) +
                             " is outside the described range [" + std::to_string(state_min_) + ", " +
                             std::to_string(state_min_ + state_count_ - 1) + "]");
  return index;
}

// Ties go to the lowest index: a strict > scan from action 0, as in dotRL.
int QLearning::GreedyActionIndex(int state_index) const {
  int best = 0;
  for (int a = 1; a < action_count_; ++a)
    if (q_[Index(state_index, a)] > q_[Index(state_index, best)]) best = a;
  return best;
}

double QLearning::MaxQ(int state_index) const { return q_[Index(state_index, GreedyActionIndex(state_index))]; }

// p(a) ∝ exp(Q(s,a) / T), sampled by one uniform draw against the cumulative sum. Q is shifted by
// its maximum first, which leaves p unchanged but keeps exp from underflowing to 0/0 for the large
// negative values a -1-per-step task produces.
int QLearning::BoltzmannActionIndex(int state_index) {
  const double temperature = temperature_;
  if (temperature == 0) return GreedyActionIndex(state_index);
  const double max_q = MaxQ(state_index);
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

const Action<int>& QLearning::Emit(int action_index) {
  action_.SetSingleValue(action_min_ + action_index);
  return action_;
}

const Action<int>& QLearning::GetActionWhenLearning(const State<int>& state) {
  const int s = StateIndex(state);
  if (action_selection_ == ActionSelection::kBoltzmann) return Emit(BoltzmannActionIndex(s));
  if (rng().NextDouble() < epsilon_) return Emit(rng().NextInt(action_count_));
  return Emit(GreedyActionIndex(s));
}

const Action<int>& QLearning::GetActionWhenNotLearning(const State<int>& state) {
  return Emit(GreedyActionIndex(StateIndex(state)));
}

// δ = r + γ max_a' Q(s',a') - Q(s,a), with no bootstrap from a terminal s'; Q(s,a) += β δ.
void QLearning::Learn(const Sample<int, int>& sample) {
  const std::size_t sa = Index(StateIndex(sample.previous_state), sample.action.SingleValue() - action_min_);
  const double next_value = sample.IsTerminal() ? 0.0 : MaxQ(StateIndex(sample.current_state));
  td_ = sample.reward + discount_ * next_value - q_[sa];
  q_[sa] += beta_ * td_;
}

// Row by row, then the row sums: the order the golden traces summed in, so Σ Q compares to the
// last bit rather than to a rounding tolerance.
double QLearning::SumOfQ() const {
  double total = 0;
  for (int s = 0; s < state_count_; ++s) {
    double row = 0;
    for (int a = 0; a < action_count_; ++a) row += q_[Index(s, a)];
    total += row;
  }
  return total;
}

}  // namespace rlbridge

RLBRIDGE_REGISTER_AGENT(rlbridge::QLearning, "q-learning", "tabular Q-learning, epsilon-greedy or Boltzmann (dotRL)");
