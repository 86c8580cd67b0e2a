#include "environments/mountain_car.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "proxies/description_taskspec.h"
#include "tests/core/scripted_rng.h"
#include "tests/environments/golden_trace.h"

namespace rlbridge {
namespace {

using testing::ExpectGoldenTrace;
using testing::GoldenClose;
using testing::ReadGoldenSection;
using testing::ReadGoldenTrace;

void Set(Component& component, const char* name, const std::string& value) {
  component.Parameters().Resolve(name, "mountain-car").SetText(value);
  component.ParametersChanged();
}

// dotRL's observation: [p, v²] (§8 #3), not refreshed at the start (§8 #2).
void MakeDotRL(MountainCar& env) {
  Set(env, "observation", "squared-velocity");
  Set(env, "start_observation", "stale");
}

Action<int> Throttle(int a) { return Action<int>{a}; }

// ---- Golden traces (relative 1e-9, see golden_trace.h).

TEST(MountainCarGolden, FullThrottleFromTheValleyWithDotRLsObservation) {
  auto trace = ReadGoldenTrace("MountainCar from (-0.5, 0) [set after StartEpisode], action 2 always");
  if (!trace) RLBRIDGE_SHARED_DATA_MISSING(testing::GoldenSkipMessage());
  MountainCar env;
  MakeDotRL(env);
  testing::GoldenRatioRng rng;
  env.BindRng(rng);
  env.StartEpisode();
  env.PlaceAt(-0.5, 0);  // the trace's s0 is the stale [0, 0]
  ExpectGoldenTrace(env, *trace, [](int) { return Throttle(2); });
}

// The same steps observe the velocity itself by default: its square is the trace's v².
TEST(MountainCarGolden, DefaultObservationIsTheSignedVelocityOfTheSameTrace) {
  auto trace = ReadGoldenTrace("MountainCar from (-0.5, 0) [set after StartEpisode], action 2 always");
  if (!trace) RLBRIDGE_SHARED_DATA_MISSING(testing::GoldenSkipMessage());
  MountainCar env;
  env.PlaceAt(-0.5, 0);
  EXPECT_EQ(env.CurrentState()[0], -0.5);  // fresh
  for (const auto& step : trace->steps) {
    env.PerformAction(Throttle(2));
    EXPECT_TRUE(GoldenClose(env.CurrentState()[0], step.state[0]));
    EXPECT_GT(env.CurrentState()[1], 0);
    EXPECT_TRUE(GoldenClose(env.CurrentState()[1] * env.CurrentState()[1], step.state[1]));
  }
}

TEST(MountainCarGolden, StartDrawsPositionThenVelocityAndDotRLLeavesTheObservationStale) {
  auto section = ReadGoldenSection("MountainCar SeqRandom StartEpisode");
  if (!section) RLBRIDGE_SHARED_DATA_MISSING(testing::GoldenSkipMessage());
  const std::string& title = section->front();
  const double position = testing::GoldenTitleValue(title, R"(Position=(\S+))");
  const double velocity = testing::GoldenTitleValue(title, R"(Velocity=(\S+))");
  ASSERT_NE(title.find("CurrentState not refreshed: [0, 0]"), std::string::npos) << title;
  for (const bool stale : {true, false}) {
    MountainCar env;
    if (stale) MakeDotRL(env);
    testing::GoldenRatioRng rng;
    env.BindRng(rng);
    env.StartEpisode();
    EXPECT_TRUE(GoldenClose(env.Position(), position));
    EXPECT_TRUE(GoldenClose(env.Velocity(), velocity));
    if (stale) {
      EXPECT_EQ(env.CurrentState()[0], 0);
      EXPECT_EQ(env.CurrentState()[1], 0);
    } else {
      EXPECT_EQ(env.CurrentState()[0], env.Position());
      EXPECT_EQ(env.CurrentState()[1], env.Velocity());
    }
  }
}

TEST(MountainCarGolden, EnergyPumpingReachesTheGoalInDotRLsStepCount) {
  auto section = ReadGoldenSection("MountainCar from (-0.5, 0), energy-pumping policy");
  if (!section) RLBRIDGE_SHARED_DATA_MISSING(testing::GoldenSkipMessage());
  const std::string& title = section->front();
  const int steps = static_cast<int>(testing::GoldenTitleValue(title, R"(terminal after (\d+) steps)"));
  const double total = testing::GoldenTitleValue(title, R"(return (-?\d+))");
  const double final_position = testing::GoldenTitleValue(title, R"(final position (\S+))");
  MountainCar env;
  env.PlaceAt(-0.5, 0);
  double sum = 0;
  int t = 0;
  while (!env.CurrentState().IsTerminal() && t < 1000) sum += env.PerformAction(Throttle(env.Velocity() >= 0 ? 2 : 0)), ++t;
  EXPECT_EQ(t, steps);
  EXPECT_EQ(sum, total);
  EXPECT_TRUE(GoldenClose(env.Position(), final_position));
  EXPECT_EQ(*env.Reported().Find("max_position")->read(), env.Position());
}

// ---- Behaviour and bounds.

TEST(MountainCarBehaviour, FreshStartObservesTheNewEpisodeAndClearsTerminal) {
  MountainCar env;
  env.PlaceAt(0.49, 0.07);
  env.PerformAction(Throttle(2));
  ASSERT_TRUE(env.CurrentState().IsTerminal());
  testing::GoldenRatioRng rng;
  env.BindRng(rng);
  env.StartEpisode();
  EXPECT_FALSE(env.CurrentState().IsTerminal());
  EXPECT_EQ(env.CurrentState()[0], env.Position());
}

TEST(MountainCarBehaviour, StaleStartKeepsValuesButCanRunTheEpisode) {
  MountainCar env;
  MakeDotRL(env);
  env.PlaceAt(0.49, 0.07);
  env.PerformAction(Throttle(2));
  ASSERT_TRUE(env.CurrentState().IsTerminal());
  const double last = env.CurrentState()[0];
  testing::GoldenRatioRng rng;
  env.BindRng(rng);
  env.StartEpisode();
  EXPECT_EQ(env.CurrentState()[0], last);
  EXPECT_FALSE(env.CurrentState().IsTerminal());
}

TEST(MountainCarBehaviour, LeftWallStopsTheCar) {
  MountainCar env;
  env.PlaceAt(-1.19, -0.07);
  env.PerformAction(Throttle(0));
  EXPECT_EQ(env.Position(), -1.2);
  EXPECT_EQ(env.Velocity(), 0);
}

TEST(MountainCarBehaviour, RefusesActionsOutsideZeroToTwo) {
  MountainCar env;
  EXPECT_THROW(env.PerformAction(Throttle(3)), std::invalid_argument);
  EXPECT_THROW(env.PerformAction(Throttle(-1)), std::invalid_argument);
}

TEST(MountainCarBehaviour, RefusesBoundsTheWrongWayRound) {
  MountainCar env;
  EXPECT_THROW(Set(env, "min_position", "1"), ParameterError);
}

TEST(MountainCarBehaviour, LongRandomRunsStayInsideTheDescriptionInBothObservations) {
  for (const char* observation : {"velocity", "squared-velocity"}) {
    MountainCar env;
    Set(env, "observation", observation);
    testing::GoldenRatioRng rng;
    env.BindRng(rng);
    const auto description = env.Description();
    std::mt19937 random(2);
    env.StartEpisode();
    for (int step = 0; step < 100000; ++step) {
      const double reward = env.PerformAction(Throttle(static_cast<int>(random() % 3)));
      ASSERT_GE(reward, *description.reward.min);
      ASSERT_LE(reward, *description.reward.max);
      for (std::size_t i = 0; i < 2; ++i) {
        const double v = env.CurrentState()[i];
        ASSERT_FALSE(std::isnan(v));
        ASSERT_GE(v, *description.state.dimensions[i].min) << observation << " dimension " << i;
        ASSERT_LE(v, *description.state.dimensions[i].max) << observation << " dimension " << i;
      }
      if (env.CurrentState().IsTerminal() || step % 1000 == 999) env.StartEpisode();
    }
  }
}

// With the default observation the Task Spec is dotRL's (golden/taskspec_strings.txt): its
// velocity bounds now describe what is observed.
TEST(MountainCarBehaviour, TaskSpecCarriesThePositionAndVelocityBounds) {
  const std::string spec = proxies::EmitTaskSpec(MountainCar().Description());
  EXPECT_EQ(spec.substr(0, spec.find(" EXTRA")),
            "VERSION RL-Glue-3.0 PROBLEMTYPE episodic DISCOUNTFACTOR 0.9 OBSERVATIONS DOUBLES (-1.2 0.6) (-0.07 0.07) "
            "ACTIONS INTS (0 2) REWARDS (-1 0)");
}

}  // namespace
}  // namespace rlbridge
