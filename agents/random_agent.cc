#include "agents/random_agent.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <type_traits>

#include "core/registry.h"

namespace rlbridge {

template <class S, class A>
void RandomAgent<S, A>::ExperimentStarted(const EnvironmentDescription<S, A>& description) {
  const std::size_t dimensions = description.action.Dimensionality();
  min_.resize(dimensions);
  max_.resize(dimensions);
  for (std::size_t i = 0; i < dimensions; ++i) {
    min_[i] = description.action.Min(i, "random agent");
    max_[i] = description.action.Max(i, "random agent");
  }
  action_.Resize(dimensions);
}

template <class S, class A>
const Action<A>& RandomAgent<S, A>::GetActionWhenLearning(const State<S>& /*state*/) {
  for (std::size_t i = 0; i < min_.size(); ++i) {
    if constexpr (std::is_same_v<A, int>) {
      // floor(u · n) as Rng::NextInt, but in 64 bits: a full int32 range holds 2^32 values.
      const std::int64_t count = static_cast<std::int64_t>(max_[i]) - min_[i] + 1;
      const auto offset = static_cast<std::int64_t>(std::floor(this->rng().NextDouble() * static_cast<double>(count)));
      action_[i] = static_cast<int>(min_[i] + std::min(offset, count - 1));
    } else
      action_[i] = min_[i] + this->rng().NextDouble() * (max_[i] - min_[i]);
  }
  return action_;
}

template class RandomAgent<int, int>;
template class RandomAgent<double, int>;
template class RandomAgent<double, double>;

}  // namespace rlbridge

RLBRIDGE_REGISTER_AGENT(rlbridge::RandomDiscreteAgent, "random", "uniformly random actions within the action bounds");
RLBRIDGE_REGISTER_AGENT(rlbridge::RandomContinuousStateAgent, "random",
                        "uniformly random actions within the action bounds");
RLBRIDGE_REGISTER_AGENT(rlbridge::RandomContinuousAgent, "random", "uniformly random actions within the action bounds");
