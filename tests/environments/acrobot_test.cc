#include "environments/acrobot.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "proxies/description_taskspec.h"
#include "tests/core/scripted_rng.h"
#include "tests/environments/golden_trace.h"

namespace rlbridge {
namespace {

using testing::ExpectGoldenTrace;
using testing::ReadGoldenTrace;

void Set(Component& component, const char* name, const std::string& value) {
  component.Parameters().Resolve(name, "acrobot").SetText(value);
  component.ParametersChanged();
}

// dotRL's integrator, reward (§8 #5) and carried start velocities (§8 #4).
void MakeDotRL(Acrobot& env) {
  Set(env, "integrator", "dotrl");
  Set(env, "reward", "dotrl");
  Set(env, "start_velocities", "carried");
}

Action<int> Torque(int a) { return Action<int>{a}; }

// ---- Golden traces (relative 1e-9, see golden_trace.h).

TEST(AcrobotGolden, FromTheConstructorStateWithPositiveTorque) {
  auto trace = ReadGoldenTrace("Acrobot from constructor state (th1=3pi/2, th2=0), action 1 always");
  if (!trace) RLBRIDGE_SHARED_DATA_MISSING(testing::GoldenSkipMessage());
  Acrobot env;
  MakeDotRL(env);
  ExpectGoldenTrace(env, *trace, [](int) { return Torque(1); });
}

TEST(AcrobotGolden, ScriptedStartThenAlternatingTorque) {
  auto trace = ReadGoldenTrace("Acrobot StartEpisode with SeqRandom, actions alternate 0/1");
  if (!trace) RLBRIDGE_SHARED_DATA_MISSING(testing::GoldenSkipMessage());
  Acrobot env;
  MakeDotRL(env);
  testing::GoldenRatioRng rng;
  env.BindRng(rng);
  env.StartEpisode();
  ExpectGoldenTrace(env, *trace, [](int t) { return Torque(t % 2); });
}

// The trace starts at rest, so dotRL's carried velocities (§8 #4) and the default's zero ones give
// it alike; with the default reward the same states pay the tip's height instead.
TEST(AcrobotGolden, DefaultStartAndHeightRewardOnTheScriptedTrace) {
  auto trace = ReadGoldenTrace("Acrobot StartEpisode with SeqRandom, actions alternate 0/1");
  if (!trace) RLBRIDGE_SHARED_DATA_MISSING(testing::GoldenSkipMessage());
  Acrobot env;
  Set(env, "integrator", "dotrl");
  testing::GoldenRatioRng rng;
  env.BindRng(rng);
  env.StartEpisode();
  for (const auto& step : trace->steps) {
    const double reward = env.PerformAction(Torque(step.t % 2));
    const auto& s = step.state;
    const double height = s[0] + (s[0] * s[4] + s[1] * s[3]);
    EXPECT_TRUE(testing::GoldenClose(reward, height - 0.01 * (s[2] * s[2] + s[5] * s[5]))) << "t=" << step.t;
  }
}

// ---- §8 #4 and #5.

TEST(AcrobotBehaviour, DefaultStartIsAtRestDotRLCarriesTheVelocities) {
  for (const bool carried : {false, true}) {
    Acrobot env;
    if (carried) Set(env, "start_velocities", "carried");
    testing::GoldenRatioRng rng;
    env.BindRng(rng);
    env.StartEpisode();
    for (int t = 0; t < 10; ++t) env.PerformAction(Torque(1));
    const double last = env.CurrentState()[2];
    ASSERT_NE(last, 0);
    env.StartEpisode();
    EXPECT_EQ(env.CurrentState()[2], carried ? last : 0.0);
  }
}

TEST(AcrobotBehaviour, HeightRewardIsMinusTwoHangingAndTwoUpright) {
  Acrobot env;
  env.PlaceAt(3 * std::numbers::pi / 2, 0, 0, 0);
  EXPECT_NEAR(env.TipHeight(), -2, 1e-15);
  env.PlaceAt(std::numbers::pi / 2, 0, 0, 0);
  EXPECT_NEAR(env.TipHeight(), 2, 1e-15);
  EXPECT_NEAR(*env.Reported().Find("tip_height")->read(), 2, 1e-15);
  // dotRL's reward sees the hanging acrobot at 0, as high as one lying level.
  Set(env, "reward", "dotrl");
  Set(env, "g", "0");
  env.PlaceAt(3 * std::numbers::pi / 2, 0, 0, 0);
  EXPECT_NEAR(env.PerformAction(Torque(1)), 0, 0.05);
}

TEST(AcrobotBehaviour, RefusesActionsOutsideZeroToOne) {
  Acrobot env;
  EXPECT_THROW(env.PerformAction(Torque(2)), std::invalid_argument);
  EXPECT_THROW(env.PerformAction(Torque(-1)), std::invalid_argument);
}

// ---- Physics beyond the traces.

// Undamped, the energy changes only by the elbow torque's work τ Δθ2. RK4 (4 steps) keeps that
// balance to 5e-3 J per 0.2 s step over random swings (measured 2.6e-3 J over 2000 steps, with
// joints up to 10 rad/s; dotRL's scheme misses it by up to 10 J).
TEST(AcrobotPhysics, UndampedEnergyChangesByTheTorquesWork) {
  Acrobot env;
  Set(env, "damping", "0");
  env.PlaceAt(3.0, 0, 0.5, 0);
  std::mt19937 random(4);
  for (int t = 0; t < 200; ++t) {
    const int action = static_cast<int>(random() % 2);
    const double energy = env.Energy();
    const double theta2 = std::atan2(env.PhysicalState()[3], env.PhysicalState()[4]);
    env.PerformAction(Torque(action));
    const double turned = std::remainder(std::atan2(env.PhysicalState()[3], env.PhysicalState()[4]) - theta2,
                                         2 * std::numbers::pi);
    EXPECT_NEAR(env.Energy() - energy, (action == 1 ? 1.0 : -1.0) * turned, 5e-3) << "step " << t;
  }
}

TEST(AcrobotPhysics, LongRandomRunsStayInsideTheDescriptionWithoutNaN) {
  Acrobot env;
  testing::GoldenRatioRng rng;
  env.BindRng(rng);
  const auto description = env.Description();
  std::mt19937 random(9);
  env.StartEpisode();
  double fastest = 0;
  for (int step = 0; step < 100000; ++step) {
    const double reward = env.PerformAction(Torque(static_cast<int>(random() % 2)));
    ASSERT_FALSE(std::isnan(reward)) << "step " << step;
    ASSERT_LE(reward, *description.reward.max);
    const auto& s = env.CurrentState();
    for (std::size_t i = 0; i < s.Dimensionality(); ++i) {
      ASSERT_FALSE(std::isnan(s[i])) << "step " << step;
      if (const auto& d = description.state.dimensions[i]; d.min) {
        ASSERT_GE(s[i], *d.min);
        ASSERT_LE(s[i], *d.max);
      }
    }
    fastest = std::max({fastest, std::abs(s[2]), std::abs(s[5])});
    if (step % 1000 == 999) env.StartEpisode();
  }
  RecordProperty("fastest_joint_speed", std::to_string(fastest));
}

Acrobot::Vector AfterOneStep(const Acrobot::Vector& start, int action, const char* integrator, const char* steps) {
  Acrobot env;
  Set(env, "integrator", integrator);
  Set(env, "rk4_steps", steps);
  env.PlaceAt(std::atan2(start[0], start[1]), start[2], std::atan2(start[3], start[4]), start[5]);
  env.PerformAction(Torque(action));
  return env.PhysicalState();
}

// Against a converged reference (RK4, 1000 steps), over states at up to 5 rad/s (the damped
// acrobot's range under random torques): the default lands far closer than dotRL's scheme
// (measured 1.4e-3 against 0.17, largest state error).
TEST(AcrobotPhysics, DefaultRk4IsMoreAccurateThanDotRLsScheme) {
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> angle(0, 2 * std::numbers::pi), speed(-5, 5);
  double rk4_error = 0, dotrl_error = 0;
  for (int i = 0; i < 100; ++i) {
    const double theta1 = angle(random), theta2 = angle(random);
    Acrobot::Vector start;
    start << std::sin(theta1), std::cos(theta1), speed(random), std::sin(theta2), std::cos(theta2), speed(random);
    const Acrobot::Vector reference = AfterOneStep(start, i % 2, "rk4", "1000");
    rk4_error = std::max(rk4_error, (AfterOneStep(start, i % 2, "rk4", "4") - reference).norm());
    dotrl_error = std::max(dotrl_error, (AfterOneStep(start, i % 2, "dotrl", "4") - reference).norm());
  }
  EXPECT_LT(rk4_error, 0.05 * dotrl_error) << "rk4 " << rk4_error << ", dotrl " << dotrl_error;
}

// dotRL could not serve the acrobot (no bounds, golden/taskspec_strings.txt); now the sines and
// cosines are bounded and the rest is UNSPEC.
TEST(AcrobotBehaviour, TaskSpecCarriesTheBoundsItHas) {
  const std::string spec = proxies::EmitTaskSpec(Acrobot().Description());
  EXPECT_NE(spec.find("OBSERVATIONS DOUBLES (2 -1 1) (UNSPEC UNSPEC) (2 -1 1) (UNSPEC UNSPEC) ACTIONS INTS (0 1) "
                      "REWARDS (UNSPEC 2)"),
            std::string::npos)
      << spec;
}

}  // namespace
}  // namespace rlbridge
