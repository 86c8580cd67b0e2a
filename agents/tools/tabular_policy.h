// The exploration policies dotRL's tabular Q-learning and SARSA share (COMPONENTS.md §5.1), over one
// row of action values Q(s, ·):
// * greedy: the argmax, ties going to the lowest index (a strict > scan from index 0);
// * ε-greedy: one draw U; if U < ε a uniform index (one more draw, NextInt), else greedy;
// * Boltzmann: p_a ∝ exp(Q(s,a)/T), one draw U, the first a with U < Σ_{b≤a} p_b (index 0 if
//   rounding leaves the sum short); T = 0 is greedy without a draw.
//
// TabularActionSelection declares the policy's parameters (action_selection, epsilon, temperature)
// on the agent that owns it, under the agent's own names, and picks the learning action.
#pragma once

#include <span>

#include "core/parameter.h"
#include "core/rng.h"

namespace rlbridge {

int GreedyIndex(std::span<const double> values);
int EpsilonGreedyIndex(std::span<const double> values, double epsilon, Rng& rng);
int BoltzmannIndex(std::span<const double> values, double temperature, Rng& rng);

class TabularActionSelection {
 public:
  enum class Kind { kEpsilonGreedy, kBoltzmann };

  // Declares the three parameters on `owner`, in the order action_selection, epsilon, temperature.
  explicit TabularActionSelection(Parametrized* owner);
  TabularActionSelection(const TabularActionSelection&) = delete;
  TabularActionSelection& operator=(const TabularActionSelection&) = delete;

  // The behaviour (learning) policy's pick, drawing in dotRL's order.
  int Choose(std::span<const double> values, Rng& rng) const;

 private:
  Choice<Kind> kind_;
  Parameter<double> epsilon_;
  Parameter<double> temperature_;
};

}  // namespace rlbridge
