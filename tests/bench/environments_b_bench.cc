// ns per PerformAction with random actions, for Kimura's robot, the continuous labyrinth and the
// triple inverted pendulum (episodes restarted when terminal, and every 1000 steps for the robot,
// which never ends). The random draw of the action is included; it is a few ns.
#include <benchmark/benchmark.h>

#include "core/rng.h"
#include "environments/continuous_labyrinth.h"
#include "environments/kimura_robot.h"
#include "environments/triple_inverted_pendulum.h"

namespace rlbridge {
namespace {

template <class Env, class Draw>
void Steps(benchmark::State& state, Draw draw) {
  Env environment;
  SeededRng rng(1, "environment"), policy(1, "agent");
  environment.BindRng(rng);
  environment.StartEpisode();
  Action<decltype(draw(policy))> action{draw(policy)};
  long t = 0;
  for (auto _ : state) {
    if (environment.CurrentState().IsTerminal() || ++t % 1000 == 0) environment.StartEpisode();
    action[0] = draw(policy);
    benchmark::DoNotOptimize(environment.PerformAction(action));
  }
  state.SetItemsProcessed(state.iterations());
}

auto FourActions = [](Rng& policy) { return policy.NextInt(4); };
auto Force = [](Rng& policy) { return -30 + 60 * policy.NextDouble(); };

void KimurasRobotStep(benchmark::State& state) { Steps<KimurasRobot>(state, FourActions); }
void ContinuousLabyrinthStep(benchmark::State& state) { Steps<ContinuousLabyrinth>(state, FourActions); }
void TripleInvertedPendulumStep(benchmark::State& state) { Steps<TripleInvertedPendulum>(state, Force); }

BENCHMARK(KimurasRobotStep);
BENCHMARK(ContinuousLabyrinthStep);
BENCHMARK(TripleInvertedPendulumStep);

}  // namespace
}  // namespace rlbridge
