#include "agents/tools/tabular_policy.h"

#include <cmath>

namespace rlbridge {

int GreedyIndex(std::span<const double> values) {
  int best = 0;
  for (std::size_t a = 1; a < values.size(); ++a)
    if (values[a] > values[best]) best = static_cast<int>(a);
  return best;
}

int EpsilonGreedyIndex(std::span<const double> values, double epsilon, Rng& rng) {
  if (rng.NextDouble() < epsilon) return rng.NextInt(static_cast<int>(values.size()));
  return GreedyIndex(values);
}

// Q is shifted by its maximum first, which leaves p unchanged but keeps exp from underflowing to
// 0/0 for the large negative values a −1-per-step task produces.
int BoltzmannIndex(std::span<const double> values, double temperature, Rng& rng) {
  if (temperature == 0) return GreedyIndex(values);
  const double max_q = values[GreedyIndex(values)];
  double total = 0;
  for (double q : values) total += std::exp((q - max_q) / temperature);
  const double u = rng.NextDouble();
  double cumulative = 0;
  for (std::size_t a = 0; a < values.size(); ++a) {
    cumulative += std::exp((values[a] - max_q) / temperature) / total;
    if (u < cumulative) return static_cast<int>(a);
  }
  return 0;
}

TabularActionSelection::TabularActionSelection(Parametrized* owner)
    : kind_(owner, "action_selection", Kind::kEpsilonGreedy,
            {{"epsilon-greedy", Kind::kEpsilonGreedy}, {"boltzmann", Kind::kBoltzmann}}, "exploration while learning"),
      epsilon_(owner, "epsilon", 0.1, {0, 0.5}, "probability of a uniformly random action (epsilon-greedy)"),
      temperature_(owner, "temperature", 1, {0, {}}, "Boltzmann temperature; 0 = greedy") {}

int TabularActionSelection::Choose(std::span<const double> values, Rng& rng) const {
  if (kind_ == Kind::kBoltzmann) return BoltzmannIndex(values, temperature_, rng);
  return EpsilonGreedyIndex(values, epsilon_, rng);
}

}  // namespace rlbridge
