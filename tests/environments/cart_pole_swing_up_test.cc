#include "environments/cart_pole_swing_up.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "core/rng.h"
#include "proxies/description_taskspec.h"
#include "tests/environments/golden_trace.h"

namespace rlbridge {
namespace {

using testing::ExpectGoldenTrace;
using testing::ReadGoldenTrace;

void Set(Component& component, const char* name, const std::string& value) {
  component.Parameters().Resolve(name, "cart-pole-swing-up").SetText(value);
  component.ParametersChanged();
}

void MakeDotRL(CartPoleSwingUp& env) { Set(env, "integrator", "dotrl"); }

Action<int> Push(int a) { return Action<int>{a}; }

// ---- Golden traces (the dotrl integrator; relative 1e-9, see golden_trace.h).

TEST(CartPoleSwingUpGolden, ActionThreeEveryStepUntilItLeavesTheTrack) {
  auto trace = ReadGoldenTrace("CartPoleSwingUp, action 3 (+5 N) always");
  if (!trace) GTEST_SKIP() << testing::GoldenSkipMessage();
  CartPoleSwingUp env;
  MakeDotRL(env);
  env.StartEpisode();
  ExpectGoldenTrace(env, *trace, [](int) { return Push(3); });
}

TEST(CartPoleSwingUpGolden, ActionsCyclingZeroToThree) {
  auto trace = ReadGoldenTrace("CartPoleSwingUp, actions cycling 0,1,2,3");
  if (!trace) GTEST_SKIP() << testing::GoldenSkipMessage();
  CartPoleSwingUp env;
  MakeDotRL(env);
  env.StartEpisode();
  ExpectGoldenTrace(env, *trace, [](int t) { return Push((t - 1) % 4); });
}

// ---- Physics beyond the traces.

// A converged reference: RK4 with 1000 steps per control interval.
CartPoleSwingUp::Vector Reference(const CartPoleSwingUp::Vector& start, int action) {
  CartPoleSwingUp env;
  Set(env, "rk4_steps", "1000");
  env.StartEpisodeAt(start[0], start[1], std::atan2(start[2], start[3]), start[4]);
  env.PerformAction(Push(action));
  return env.PhysicalState();
}

double StepError(CartPoleSwingUp& env, const CartPoleSwingUp::Vector& start, int action) {
  env.StartEpisodeAt(start[0], start[1], std::atan2(start[2], start[3]), start[4]);
  env.PerformAction(Push(action));
  return (env.PhysicalState() - Reference(start, action)).norm();
}

// The default RK4 (2 steps per 0.1 s) is far closer to the exact solution than dotRL's scheme, over
// states from hanging to spinning at 10 rad/s: measured 1.6e-3 against 0.10 (largest state error).
TEST(CartPoleSwingUpPhysics, DefaultRk4IsMoreAccurateThanDotRLsScheme) {
  CartPoleSwingUp rk4;
  CartPoleSwingUp dotrl;
  MakeDotRL(dotrl);
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> angle(0, 2 * std::numbers::pi), speed(-10, 10), velocity(-3, 3);
  double rk4_error = 0, dotrl_error = 0;
  for (int i = 0; i < 200; ++i) {
    const double theta = angle(random);
    CartPoleSwingUp::Vector start;
    start << 0, velocity(random), std::sin(theta), std::cos(theta), speed(random);
    const int action = i % 4;
    rk4_error = std::max(rk4_error, StepError(rk4, start, action));
    dotrl_error = std::max(dotrl_error, StepError(dotrl, start, action));
  }
  RecordProperty("rk4_max_error", std::to_string(rk4_error));
  RecordProperty("dotrl_max_error", std::to_string(dotrl_error));
  EXPECT_LT(rk4_error, 0.05 * dotrl_error) << "rk4 " << rk4_error << ", dotrl " << dotrl_error;
}

// Without friction the energy changes only by the force's work F·Δx. RK4's error in that balance
// over one 0.1 s step stays below 1e-4 J (energies here are up to ~5 J).
TEST(CartPoleSwingUpPhysics, FrictionlessEnergyChangesByTheWorkOfTheForce) {
  CartPoleSwingUp env;
  Set(env, "mic", "0");
  Set(env, "mip", "0");
  Set(env, "rk4_steps", "10");
  Set(env, "min_x", "-10");
  Set(env, "max_x", "10");
  env.StartEpisodeAt(0, 0, 3.0, 0);
  std::mt19937 random(3);
  for (int t = 0; t < 50 && !env.CurrentState().IsTerminal(); ++t) {
    const int action = static_cast<int>(random() % 4);
    const double energy = env.Energy(), x = env.PhysicalState()[0];
    env.PerformAction(Push(action));
    const double work = CartPoleSwingUp::kForces[action] * (env.PhysicalState()[0] - x);
    EXPECT_NEAR(env.Energy() - energy, work, 1e-4) << "step " << t;
  }
}

// At rest upright or hanging, with the tiny ±0.1 N pushes, nothing but a slow drift happens, and
// the hanging pole's height is paid as cos θ = -1.
TEST(CartPoleSwingUpPhysics, HangingPoleAtRestPaysMinusOne) {
  CartPoleSwingUp env;
  env.StartEpisode();
  EXPECT_NEAR(env.PerformAction(Push(2)), -1, 1e-6);
  EXPECT_NEAR(env.PoleAngle(), std::numbers::pi, 1e-3);
}

TEST(CartPoleSwingUpPhysics, LongRandomRunsStayInsideTheDescriptionWithoutNaN) {
  CartPoleSwingUp env;
  const auto description = env.Description();
  std::mt19937 random(11);
  int episodes = 0;
  env.StartEpisode();
  for (int step = 0; step < 100000; ++step) {
    const double reward = env.PerformAction(Push(static_cast<int>(random() % 4)));
    ASSERT_FALSE(std::isnan(reward)) << "step " << step;
    ASSERT_GE(reward, *description.reward.min);
    ASSERT_LE(reward, *description.reward.max);
    const auto& state = env.CurrentState();
    for (std::size_t i = 0; i < state.Dimensionality(); ++i) {
      ASSERT_FALSE(std::isnan(state[i])) << "step " << step;
      if (i == 0 && state.IsTerminal()) continue;  // the step that leaves the track ends outside it
      ASSERT_GE(state[i], *description.state.dimensions[i].min) << "dimension " << i << ", step " << step;
      ASSERT_LE(state[i], *description.state.dimensions[i].max) << "dimension " << i << ", step " << step;
    }
    if (state.IsTerminal() || step % 500 == 499) env.StartEpisode(), ++episodes;
  }
  EXPECT_GT(episodes, 100);
}

TEST(CartPoleSwingUpBehaviour, LeavingTheTrackPaysThePenaltyAndEnds) {
  CartPoleSwingUp env;
  env.StartEpisode();
  double reward = 0;
  int steps = 0;
  while (!env.CurrentState().IsTerminal()) reward = env.PerformAction(Push(3)), ++steps;
  EXPECT_EQ(reward, -100);
  EXPECT_GT(env.CurrentState()[0], 2.4);
  EXPECT_EQ(steps, 11);  // as in the golden trace, with RK4 too
}

TEST(CartPoleSwingUpBehaviour, RefusesActionsOutsideZeroToThree) {
  CartPoleSwingUp env;
  EXPECT_THROW(env.PerformAction(Push(4)), std::invalid_argument);
  EXPECT_THROW(env.PerformAction(Push(-1)), std::invalid_argument);
}

TEST(CartPoleSwingUpBehaviour, PublishesThePoleAngleAndCartPosition) {
  CartPoleSwingUp env;
  env.StartEpisodeAt(0.5, 0, 1.0, 0);
  EXPECT_NEAR(*env.Reported().Find("pole_angle")->read(), 1.0, 1e-15);
  EXPECT_EQ(*env.Reported().Find("cart_position")->read(), 0.5);
}

// The Task Spec carries the DOUBLES bounds, and with the defaults it is dotRL's
// (golden/taskspec_strings.txt), followed by our EXTRA word with the averages and deviations.
TEST(CartPoleSwingUpBehaviour, TaskSpecCarriesTheBoundsDotRLWrote) {
  const std::string spec = proxies::EmitTaskSpec(CartPoleSwingUp().Description());
  EXPECT_EQ(spec.substr(0, spec.find(" EXTRA")),
            "VERSION RL-Glue-3.0 PROBLEMTYPE episodic DISCOUNTFACTOR 0.9 OBSERVATIONS DOUBLES (-2.4 2.4) (-100 100) "
            "(2 -1 1) (-100 100) ACTIONS INTS (0 3) REWARDS (-100 1)");
}

}  // namespace
}  // namespace rlbridge
