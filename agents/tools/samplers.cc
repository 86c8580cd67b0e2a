#include "agents/tools/samplers.h"

#include <cmath>
#include <numbers>

namespace rlbridge {

double SampleFromNormal(Rng& rng, double mean, double std_dev) {
  const double z = -std::log(1.0 - rng.NextDouble());
  const double alpha = rng.NextDouble() * std::numbers::pi * 2;
  const double norm = std::sqrt(z * 2) * std::cos(alpha);
  return mean + norm * std_dev;
}

int SampleIndexByWeights(std::span<const double> weights, double total, Rng& rng) {
  const double draw = rng.NextDouble() * total;
  double cumulative = 0;
  for (std::size_t i = 0; i < weights.size(); ++i)
    if (draw <= (cumulative += weights[i])) return static_cast<int>(i);
  return static_cast<int>(weights.size()) - 1;
}

}  // namespace rlbridge
