// The Gymnasium classic-control five (environments/classic_*.h): descriptions with Gymnasium's bounds,
// termination rules, refused actions and states, float32 observations, Gymnasium-style seeding and
// the registry names. Equality with Gymnasium itself is classic_control_oracle_test.py's.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <vector>

#include "core/registry.h"
#include "environments/classic_acrobot.h"
#include "environments/classic_cart_pole.h"
#include "environments/classic_control.h"
#include "environments/classic_mountain_car.h"
#include "environments/classic_mountain_car_continuous.h"
#include "environments/classic_pendulum.h"
#include "environments/numerics/numpy_random.h"
#include "tests/core/scripted_rng.h"

namespace rlbridge {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(ClassicControl, CartPoleDescriptionKeepsGymnasiumsInfiniteVelocityBounds) {
  const auto d = CartPoleV1().Description();
  ASSERT_EQ(d.state.Dimensionality(), 4u);
  EXPECT_EQ(*d.state.dimensions[0].max, static_cast<double>(4.8f));
  EXPECT_EQ(*d.state.dimensions[1].max, kInf);
  EXPECT_EQ(*d.state.dimensions[1].min, -kInf);
  EXPECT_EQ(*d.state.dimensions[2].max, static_cast<double>(static_cast<float>(24 * std::numbers::pi / 180)));
  EXPECT_EQ(*d.state.dimensions[3].max, kInf);
  EXPECT_EQ(d.action.Count(0, "test"), 2);
}

TEST(ClassicControl, DescriptionsCarryGymnasiumsBounds) {
  EXPECT_EQ(*MountainCarV0().Description().state.dimensions[1].max, static_cast<double>(0.07f));
  EXPECT_EQ(MountainCarV0().Description().action.Count(0, "test"), 3);
  EXPECT_EQ(*MountainCarContinuousV0().Description().action.dimensions[0].min, -1.0);
  EXPECT_EQ(*AcrobotV1().Description().state.dimensions[5].max, static_cast<double>(static_cast<float>(9 * std::numbers::pi)));
  const auto pendulum = PendulumV1().Description();
  EXPECT_EQ(*pendulum.action.dimensions[0].max, 2.0);
  EXPECT_EQ(*pendulum.state.dimensions[2].min, -8.0);
}

TEST(ClassicControl, CartPoleTerminatesBeyondTwelveDegreesAndPaysOneThenZero) {
  CartPoleV1 env;
  const double state[4] = {0, 0, 0.2094, 5.0};
  env.SetState(state);
  EXPECT_EQ(env.PerformAction(Action<int>{1}), 1.0);
  EXPECT_TRUE(env.CurrentState().IsTerminal());
  EXPECT_EQ(env.PerformAction(Action<int>{1}), 0.0);  // past the end, as Gymnasium pays it
}

TEST(ClassicControl, CartPoleObservationIsTheStateRoundedToFloat32) {
  CartPoleV1 env;
  const double state[4] = {0.1, 0.2, 0.03, 0.4};
  env.SetState(state);
  EXPECT_EQ(env.CurrentState()[0], static_cast<double>(0.1f));
  EXPECT_NE(env.CurrentState()[0], 0.1);
}

TEST(ClassicControl, MountainCarGoalNeedsGoalVelocity) {
  MountainCarV0 env;
  env.Parameters().Resolve("goal_velocity", "test").SetText("0.05");
  const double state[2] = {0.49, 0.03};
  env.SetState(state);
  env.PerformAction(Action<int>{2});
  EXPECT_FALSE(env.CurrentState().IsTerminal());  // past 0.5 but slower than 0.05
  MountainCarV0 plain;
  plain.SetState(state);
  EXPECT_EQ(plain.PerformAction(Action<int>{2}), -1.0);
  EXPECT_TRUE(plain.CurrentState().IsTerminal());
}

TEST(ClassicControl, MountainCarContinuousPaysHundredAtTheGoalLessTheActionCost) {
  MountainCarContinuousV0 env;
  const double state[2] = {0.44, 0.06};
  env.SetState(state);
  const double reward = env.PerformAction(Action<double>{0.5});
  EXPECT_TRUE(env.CurrentState().IsTerminal());
  EXPECT_DOUBLE_EQ(reward, 100.0 - 0.025);
}

TEST(ClassicControl, AcrobotEndsWhenTheTipRisesAboveOneLink) {
  AcrobotV1 env;
  const double hanging[4] = {0, 0, 0, 0};
  env.SetState(hanging);
  EXPECT_EQ(env.PerformAction(Action<int>{1}), -1.0);
  EXPECT_FALSE(env.CurrentState().IsTerminal());
  const double up[4] = {std::numbers::pi, 0, 0, 0};
  env.SetState(up);
  EXPECT_EQ(env.PerformAction(Action<int>{1}), 0.0);
  EXPECT_TRUE(env.CurrentState().IsTerminal());
}

TEST(ClassicControl, PendulumNeverTerminatesAndCostsTheAngleSquared) {
  PendulumV1 env;
  const double state[2] = {1.0, 0.0};
  env.SetState(state);
  EXPECT_DOUBLE_EQ(env.PerformAction(Action<double>{0}), -1.0);
  EXPECT_FALSE(env.CurrentState().IsTerminal());
}

TEST(ClassicControl, RefusesActionsOutsideTheSpaceAndStatesOfTheWrongLength) {
  CartPoleV1 cart_pole;
  EXPECT_THROW(cart_pole.PerformAction(Action<int>{2}), std::invalid_argument);
  EXPECT_THROW(cart_pole.SetState(std::vector<double>{1, 2}), std::invalid_argument);
  AcrobotV1 acrobot;
  EXPECT_THROW(acrobot.PerformAction(Action<int>{3}), std::invalid_argument);
  EXPECT_THROW(PendulumV1().SetState(std::vector<double>{1}), std::invalid_argument);
}

TEST(ClassicControl, NumpyPcg64MatchesNumpysFirstDrawForSeedZero) {
  // np.random.default_rng(0).random() and the PCG64 state NumPy 2.4 reports for SeedSequence(0);
  // the oracle test checks 100 seeds live against NumPy.
  numpy_random::Pcg64 generator(0);
  EXPECT_EQ(generator.StateHigh(), 0x1aa1b5345996452dULL);
  EXPECT_EQ(generator.StateLow(), 0x09585eb7a69561e3ULL);
  EXPECT_EQ(generator.NextDouble(), 0.6369616873214543);
}

TEST(ClassicControl, GymnasiumSeedParameterMakesStartsRepeatable) {
  auto start = [](const char* seed) {
    PendulumV1 env;
    testing::GoldenRatioRng rng;
    env.BindRng(rng);
    env.Parameters().Resolve("gymnasium_seed", "test").SetText(seed);
    env.ParametersChanged();
    env.StartEpisode();
    return env.Angle();
  };
  EXPECT_EQ(start("5"), start("5"));
  EXPECT_NE(start("5"), start("6"));
}

TEST(ClassicControl, UnseededStartsDrawFromTheExperimentsStream) {
  CartPoleV1 a, b;
  testing::GoldenRatioRng rng_a, rng_b;
  a.BindRng(rng_a);
  b.BindRng(rng_b);
  a.StartEpisode();
  b.StartEpisode();
  EXPECT_EQ(a.CurrentState(), b.CurrentState());
  EXPECT_LT(std::abs(a.CurrentState()[0]), 0.05);
}

TEST(ClassicControl, RegisteredUnderGymnasiumsIdsWithStepLimits) {
  for (const char* name : {"CartPole-v1", "MountainCar-v0", "Acrobot-v1"})
    EXPECT_NE(Registry::Instance().Make(ComponentKind::kEnvironment, name, ProblemTypeOf<double, int>()), nullptr) << name;
  for (const char* name : {"MountainCarContinuous-v0", "Pendulum-v1"})
    EXPECT_NE(Registry::Instance().Make(ComponentKind::kEnvironment, name, ProblemTypeOf<double, double>()), nullptr) << name;
  EXPECT_EQ(classic_control::GymnasiumStepLimit("MountainCarContinuous-v0"), 999);
  EXPECT_EQ(classic_control::GymnasiumStepLimit("mountain-car"), std::nullopt);
}

}  // namespace
}  // namespace rlbridge
