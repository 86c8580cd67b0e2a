// Uniformly random actions within the described action bounds (dotRL's RandomAgent, COMPONENTS.md
// §5.6), for every problem type: an int dimension draws min + NextInt(max - min + 1), a double one
// min + u (max - min). The same policy whether learning or not; a baseline and a smoke test.
#pragma once

#include <vector>

#include "core/component.h"

namespace rlbridge {

template <class S, class A>
class RandomAgent final : public Agent<S, A> {
 public:
  void ExperimentStarted(const EnvironmentDescription<S, A>& description) override;
  const Action<A>& GetActionWhenLearning(const State<S>& state) override;
  const Action<A>& GetActionWhenNotLearning(const State<S>& state) override { return GetActionWhenLearning(state); }

 private:
  std::vector<A> min_, max_;
  Action<A> action_;
};

// Single-token names for the registration lines.
using RandomDiscreteAgent = RandomAgent<int, int>;
using RandomContinuousStateAgent = RandomAgent<double, int>;
using RandomContinuousAgent = RandomAgent<double, double>;

extern template class RandomAgent<int, int>;
extern template class RandomAgent<double, int>;
extern template class RandomAgent<double, double>;

}  // namespace rlbridge
