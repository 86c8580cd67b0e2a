// ns per PerformAction of each environment with random actions inside its described action space
// (issue 9's targets: <= 100 ns for the classic-control ones). Actions are drawn before timing
// starts, so the loop times the environment alone; an episode that ends restarts (rarely, and
// outside the action's own cost only for the few environments with a start draw).
#include <benchmark/benchmark.h>

#include <array>
#include <random>
#include <string>

#include "core/rng.h"
#include "environments/cart_pole_swing_up.h"
#include "environments/robot_weightlifting.h"

namespace rlbridge {
namespace {

constexpr std::size_t kActions = 4096;  // a power of two: the index wraps with a mask

// Int actions uniformly in [0, count).
std::array<Action<int>, kActions> IntActions(int count) {
  std::mt19937 random(1);
  std::array<Action<int>, kActions> actions;
  for (auto& action : actions) action = Action<int>{static_cast<int>(random() % count)};
  return actions;
}

template <class Env, class Actions>
void Run(benchmark::State& state, Env& env, const Actions& actions) {
  SeededRng rng(1, "environment");
  env.BindRng(rng);
  env.StartEpisode();
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(env.PerformAction(actions[i++ & (kActions - 1)]));
    if (env.CurrentState().IsTerminal()) env.StartEpisode();
  }
  state.SetItemsProcessed(state.iterations());
}

template <class Env>
void Configure(Env& env, benchmark::State& state, const char* integrator) {
  env.Parameters().Resolve("integrator", "bench").SetText(integrator);
  env.ParametersChanged();
  state.SetLabel(std::string("integrator=") + integrator);
}

void CartPoleSwingUpStep(benchmark::State& state, const char* integrator) {
  CartPoleSwingUp env;
  Configure(env, state, integrator);
  Run(state, env, IntActions(4));
}
BENCHMARK_CAPTURE(CartPoleSwingUpStep, rk4, "rk4");
BENCHMARK_CAPTURE(CartPoleSwingUpStep, dotrl, "dotrl");

void RobotWeightliftingStep(benchmark::State& state, const char* integrator) {
  RobotWeightlifting env;
  Configure(env, state, integrator);
  std::mt19937 random(1);
  std::uniform_real_distribution<double> torque(-50, 50);
  static std::array<Action<double>, kActions> actions;
  for (auto& action : actions) action = Action<double>{torque(random), torque(random), torque(random)};
  Run(state, env, actions);
}
BENCHMARK_CAPTURE(RobotWeightliftingStep, rk4, "rk4");
BENCHMARK_CAPTURE(RobotWeightliftingStep, dotrl, "dotrl");

}  // namespace
}  // namespace rlbridge

BENCHMARK_MAIN();
