// ns per PerformAction of each environment with random actions inside its described action space
// (issue 9's targets: <= 100 ns for the classic-control ones). Besides the defaults, rows show
// dotRL's integrator and a cheaper RK4 setting (fewer steps: faster, less accurate; the headers
// give the accuracy of each). Actions are drawn before timing
// starts, so the loop times the environment alone; an episode that ends restarts (rarely, and
// outside the action's own cost only for the few environments with a start draw).
#include <benchmark/benchmark.h>

#include <array>
#include <random>
#include <string>

#include "core/rng.h"
#include "environments/acrobot.h"
#include "environments/cart_pole_swing_up.h"
#include "environments/classic_acrobot.h"
#include "environments/classic_cart_pole.h"
#include "environments/classic_mountain_car.h"
#include "environments/classic_mountain_car_continuous.h"
#include "environments/classic_pendulum.h"
#include "environments/mountain_car.h"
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

// `setting` is "name=value" (empty for the defaults); it also labels the row.
void Configure(Component& env, benchmark::State& state, const std::string& setting) {
  if (!setting.empty()) {
    const auto equals = setting.find('=');
    env.Parameters().Resolve(setting.substr(0, equals), "bench").SetText(setting.substr(equals + 1));
    env.ParametersChanged();
  }
  state.SetLabel(setting.empty() ? "defaults" : setting);
}

void CartPoleSwingUpStep(benchmark::State& state, const std::string& setting) {
  CartPoleSwingUp env;
  Configure(env, state, setting);
  Run(state, env, IntActions(4));
}
BENCHMARK_CAPTURE(CartPoleSwingUpStep, defaults, "");
BENCHMARK_CAPTURE(CartPoleSwingUpStep, rk4_steps_1, "rk4_steps=1");
BENCHMARK_CAPTURE(CartPoleSwingUpStep, dotrl, "integrator=dotrl");

void MountainCarStep(benchmark::State& state, const std::string& setting) {
  MountainCar env;
  Configure(env, state, setting);
  Run(state, env, IntActions(3));
}
BENCHMARK_CAPTURE(MountainCarStep, defaults, "");

void AcrobotStep(benchmark::State& state, const std::string& setting) {
  Acrobot env;
  Configure(env, state, setting);
  Run(state, env, IntActions(2));
}
BENCHMARK_CAPTURE(AcrobotStep, defaults, "");
BENCHMARK_CAPTURE(AcrobotStep, rk4_steps_2, "rk4_steps=2");
BENCHMARK_CAPTURE(AcrobotStep, dotrl, "integrator=dotrl");

void RobotWeightliftingStep(benchmark::State& state, const std::string& setting) {
  RobotWeightlifting env;
  Configure(env, state, setting);
  std::mt19937 random(1);
  std::uniform_real_distribution<double> torque(-50, 50);
  static std::array<Action<double>, kActions> actions;
  for (auto& action : actions) action = Action<double>{torque(random), torque(random), torque(random)};
  Run(state, env, actions);
}
BENCHMARK_CAPTURE(RobotWeightliftingStep, defaults, "");
BENCHMARK_CAPTURE(RobotWeightliftingStep, dotrl, "integrator=dotrl");

// Gymnasium's classic control (environments/classic_*.h), bit for bit Gymnasium's steps; compare
// EnvPool's C++ steps of the same tasks. The continuous ones take actions uniform in 1.2 x their
// bounds, so some are clipped.
std::array<Action<double>, kActions> DoubleActions(double bound) {
  std::mt19937 random(1);
  std::uniform_real_distribution<double> value(-1.2 * bound, 1.2 * bound);
  std::array<Action<double>, kActions> actions;
  for (auto& action : actions) action = Action<double>{value(random)};
  return actions;
}

void CartPoleV1Step(benchmark::State& state) {
  CartPoleV1 env;
  Run(state, env, IntActions(2));
}
BENCHMARK(CartPoleV1Step);

void MountainCarV0Step(benchmark::State& state) {
  MountainCarV0 env;
  Run(state, env, IntActions(3));
}
BENCHMARK(MountainCarV0Step);

void MountainCarContinuousV0Step(benchmark::State& state) {
  MountainCarContinuousV0 env;
  static const auto actions = DoubleActions(1.0);
  Run(state, env, actions);
}
BENCHMARK(MountainCarContinuousV0Step);

void AcrobotV1Step(benchmark::State& state) {
  AcrobotV1 env;
  Run(state, env, IntActions(3));
}
BENCHMARK(AcrobotV1Step);

void PendulumV1Step(benchmark::State& state) {
  PendulumV1 env;
  static const auto actions = DoubleActions(2.0);
  Run(state, env, actions);
}
BENCHMARK(PendulumV1Step);

}  // namespace
}  // namespace rlbridge

BENCHMARK_MAIN();
