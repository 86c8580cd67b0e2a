#include "environments/robot_weightlifting.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "proxies/description_taskspec.h"
#include "tests/core/scripted_rng.h"
#include "tests/environments/golden_trace.h"
#include "tests/support/sanitizer_scale.h"

namespace rlbridge {
namespace {

using testing::ExpectGoldenTrace;
using testing::ReadGoldenTrace;

void Set(Component& component, const char* name, const std::string& value) {
  component.Parameters().Resolve(name, "robot-weightlifting").SetText(value);
  component.ParametersChanged();
}

// dotRL's behaviour: its integrator and its 1 N·m torque limit (§8 #13).
void MakeDotRL(RobotWeightlifting& env) {
  Set(env, "integrator", "dotrl");
  Set(env, "max_tau", "1");
}

Action<double> Torques(double a, double b, double c) { return Action<double>{a, b, c}; }

// ---- Golden traces (relative 1e-9, see golden_trace.h).

TEST(RobotWeightliftingGolden, LightLoadFallsUnderZeroTorqueAndCrashes) {
  auto trace = ReadGoldenTrace("RobotWeightlifting, Load=0 (m=0.5), zero torque");
  if (!trace) RLBRIDGE_SHARED_DATA_MISSING(testing::GoldenSkipMessage());
  RobotWeightlifting env;
  MakeDotRL(env);
  env.StartEpisodeWithLoad(0);
  ExpectGoldenTrace(env, *trace, [](int) { return Torques(0, 0, 0); });
}

TEST(RobotWeightliftingGolden, HeavyLoadWithClippedTorquesCrashes) {
  auto trace = ReadGoldenTrace("RobotWeightlifting, Load=3 (m=3.5), u=[50,-50,2]");
  if (!trace) RLBRIDGE_SHARED_DATA_MISSING(testing::GoldenSkipMessage());
  RobotWeightlifting env;
  MakeDotRL(env);
  env.StartEpisodeWithLoad(3);
  ExpectGoldenTrace(env, *trace, [](int) { return Torques(50, -50, 2); });
}

// ---- Start, actions, description.

// One draw is discarded, the second picks the load: u_2 = 0.236 < 0.5 gives min_load, u_4 = 0.472
// too, u_6 = 0.708 max_load.
TEST(RobotWeightliftingBehaviour, StartDiscardsOneDrawThenPicksTheLoad) {
  RobotWeightlifting env;
  testing::GoldenRatioRng rng;
  env.BindRng(rng);
  env.StartEpisode();
  EXPECT_EQ(env.Load(), 0);
  env.StartEpisode();
  EXPECT_EQ(env.Load(), 0);
  env.StartEpisode();
  EXPECT_EQ(env.Load(), 3);
  EXPECT_EQ(*env.Reported().Find("load")->read(), 3);
}

TEST(RobotWeightliftingBehaviour, StartsHangingUnderTheCrossbeam) {
  RobotWeightlifting env;
  env.StartEpisodeWithLoad(0);
  const auto& s = env.CurrentState();
  EXPECT_EQ(s[0], 0);
  EXPECT_DOUBLE_EQ(s[2], -std::numbers::pi / 2);
  EXPECT_DOUBLE_EQ(s[4], -std::numbers::pi);
  EXPECT_NEAR(*env.Reported().Find("tip_height")->read(), -1, 1e-15);
}

// §8 #13: with the default max_tau = 50 the described torques act in full and cost nothing;
// dotRL's max_tau = 1 clips them and charges tau_penalty per N·m clipped.
TEST(RobotWeightliftingBehaviour, TorquesInsideTheDescriptionAreNotPenalisedByDefault) {
  RobotWeightlifting fixed, dotrl;
  Set(dotrl, "max_tau", "1");
  fixed.StartEpisodeWithLoad(0);
  dotrl.StartEpisodeWithLoad(0);
  const double r_fixed = fixed.PerformAction(Torques(0, 0, 2));
  const double r_dotrl = dotrl.PerformAction(Torques(0, 0, 2));
  // Nearly the same motion, but dotRL's reward carries 0.025 * 1 of penalty, and its wrist got 1 N·m
  // where the default's got 2.
  EXPECT_NEAR(r_fixed - r_dotrl, 0.025, 0.01);
  EXPECT_GT(fixed.JointState()[5], dotrl.JointState()[5]);
}

TEST(RobotWeightliftingBehaviour, DefaultTorqueLimitCanHoldTheArmUpDotRLsCannot) {
  // Full shoulder torque against gravity: with 50 N·m the shoulder rises, with 1 N·m it falls.
  RobotWeightlifting fixed, dotrl;
  Set(dotrl, "max_tau", "1");
  fixed.StartEpisodeWithLoad(0);
  dotrl.StartEpisodeWithLoad(0);
  fixed.PerformAction(Torques(50, 0, 0));
  dotrl.PerformAction(Torques(50, 0, 0));
  EXPECT_GT(fixed.JointState()[0], 0);
  EXPECT_LT(dotrl.JointState()[0], 0);
}

TEST(RobotWeightliftingBehaviour, RefusesNonFiniteOrWronglySizedTorques) {
  RobotWeightlifting env;
  EXPECT_THROW(env.PerformAction(Torques(std::nan(""), 0, 0)), std::invalid_argument);
  EXPECT_THROW(env.PerformAction(Torques(0, std::numeric_limits<double>::infinity(), 0)), std::invalid_argument);
  EXPECT_THROW(env.PerformAction(Action<double>{1, 2}), std::invalid_argument);
}

// §8 #14: the described reward range holds the rewards that occur; dotRL's (-4, 4) on request.
TEST(RobotWeightliftingBehaviour, RewardRangeIsTheActualOneOrDotRLs) {
  RobotWeightlifting env;
  auto reward = env.Description().reward;
  EXPECT_DOUBLE_EQ(*reward.max, 10);
  EXPECT_DOUBLE_EQ(*reward.min, -100);  // a crash; the standard reward stays above about -11.1
  Set(env, "max_tau", "1");
  EXPECT_DOUBLE_EQ(*env.Description().reward.min, -100 - 0.025 * 3 * 49);
  Set(env, "reward_range", "dotrl");
  reward = env.Description().reward;
  EXPECT_EQ(*reward.min, -4);
  EXPECT_EQ(*reward.max, 4);
}

TEST(RobotWeightliftingBehaviour, TaskSpecCarriesTheTorqueBounds) {
  const std::string spec = proxies::EmitTaskSpec(RobotWeightlifting().Description());
  EXPECT_NE(spec.find("OBSERVATIONS DOUBLES (6 UNSPEC UNSPEC) ACTIONS DOUBLES (3 -50 50) REWARDS (-100 10)"),
            std::string::npos)
      << spec;
}

// ---- Physics beyond the traces.

// Zero torque and no friction: the energy is conserved. Over 15 steps of a fall through the whole
// swing (max_arc near π), RK4's drift stays below 1e-3 of |E| (measured 1.3e-4 with the heavy
// load), dotRL's scheme drifts by more than 1e-2 (measured 1.6e-2 and 4.7e-2).
TEST(RobotWeightliftingPhysics, ZeroTorqueConservesEnergy) {
  for (double load : {0.0, 3.0}) {
    RobotWeightlifting rk4, dotrl;
    Set(dotrl, "integrator", "dotrl");
    Set(rk4, "max_arc", "3.14");
    Set(dotrl, "max_arc", "3.14");
    rk4.StartEpisodeWithLoad(load);
    dotrl.StartEpisodeWithLoad(load);
    const double start = rk4.Energy();
    double rk4_drift = 0, dotrl_drift = 0;
    for (int t = 0; t < 15 && !rk4.CurrentState().IsTerminal() && !dotrl.CurrentState().IsTerminal(); ++t) {
      rk4.PerformAction(Torques(0, 0, 0));
      dotrl.PerformAction(Torques(0, 0, 0));
      rk4_drift = std::max(rk4_drift, std::abs(rk4.Energy() - start));
      dotrl_drift = std::max(dotrl_drift, std::abs(dotrl.Energy() - start));
    }
    EXPECT_LT(rk4_drift, 1e-3 * std::abs(start)) << "load " << load;
    EXPECT_GT(dotrl_drift, 1e-2 * std::abs(start)) << "load " << load;
  }
}

TEST(RobotWeightliftingPhysics, LongRandomRunsGiveNoNaNAndRewardsInsideTheDescription) {
  RobotWeightlifting env;
  testing::GoldenRatioRng rng;
  env.BindRng(rng);
  const auto description = env.Description();
  std::mt19937 random(5);
  std::uniform_real_distribution<double> torque(-50, 50);
  env.StartEpisode();
  int crashes = 0;
  for (long step = 0; step < testing::UnderSanitizers(100000); ++step) {
    const double reward = env.PerformAction(Torques(torque(random), torque(random), torque(random)));
    ASSERT_FALSE(std::isnan(reward)) << "step " << step;
    ASSERT_GE(reward, *description.reward.min) << "step " << step;
    ASSERT_LE(reward, *description.reward.max) << "step " << step;
    for (double v : env.CurrentState().Values()) ASSERT_FALSE(std::isnan(v)) << "step " << step;
    if (env.CurrentState().IsTerminal()) env.StartEpisode(), ++crashes;
  }
  EXPECT_GT(crashes, testing::UnderSanitizers(100));
}

// The arm folded back through its own first link is a crash, even inside max_arc.
TEST(RobotWeightliftingBehaviour, LastLinkCrossingTheRigIsACrash) {
  RobotWeightlifting env;
  env.StartEpisodeWithLoad(0);
  // From hanging, bend the elbow back hard: the last link swings into the cantilever or link 1.
  double reward = 0;
  for (int t = 0; t < 100 && !env.CurrentState().IsTerminal(); ++t) reward = env.PerformAction(Torques(0, 0, -50));
  EXPECT_TRUE(env.CurrentState().IsTerminal());
  EXPECT_EQ(reward, -100);
}

}  // namespace
}  // namespace rlbridge
