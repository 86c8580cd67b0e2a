#include "environments/kimura_robot.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/rng.h"
#include "tests/core/scripted_rng.h"
#include "tests/environments/golden_trace.h"

namespace rlbridge {
namespace {

using testing::CloseTo;

constexpr const char* kTrace = "KimurasRobot SeqRandom, actions 0,1,3,2 repeating";

void Set(KimurasRobot& robot, const char* name, const char* value) {
  robot.Parameters().Resolve(name, "kimura-robot").SetText(value);
  robot.ParametersChanged();
}

double Step(KimurasRobot& robot, int action) { return robot.PerformAction(Action<int>{action}); }

TEST(KimurasRobotTest, DotRLModeReproducesTheGoldenTrace) {
  testing::GoldenTrace trace;
  RLBRIDGE_LOAD_GOLDEN(kTrace, trace);
  KimurasRobot robot;
  Set(robot, "compatibility", "dotrl");
  testing::GoldenRatioRng rng;
  robot.BindRng(rng);
  robot.StartEpisode();
  ASSERT_EQ(trace.s0.size(), 2u);
  EXPECT_EQ(robot.CurrentState()[0], trace.s0[0]);  // the stale constructor observation [0, 0] (§8 #2)
  EXPECT_EQ(robot.CurrentState()[1], trace.s0[1]);
  double sum = 0;
  for (const testing::GoldenStep& golden : trace.steps) {
    const double reward = Step(robot, static_cast<int>(golden.action.at(0)));
    sum += reward;
    EXPECT_TRUE(CloseTo(reward, golden.reward)) << "t=" << golden.t;
    EXPECT_TRUE(CloseTo(sum, golden.sum)) << "t=" << golden.t;
    EXPECT_EQ(robot.CurrentState().IsTerminal(), golden.terminal) << "t=" << golden.t;
    ASSERT_EQ(golden.state.size(), 2u);
    for (int i = 0; i < 2; ++i) EXPECT_TRUE(CloseTo(robot.CurrentState()[i], golden.state[i])) << "t=" << golden.t;
  }
}

// The fix changes the reward only: the arcs follow the trace, the first observation is the start,
// and every step's reward is the trace's plus the distance the body moved (0 with the tip in the air).
TEST(KimurasRobotTest, FixedModeAddsTheDistanceToTheTracesRewards) {
  testing::GoldenTrace trace;
  RLBRIDGE_LOAD_GOLDEN(kTrace, trace);
  KimurasRobot robot;
  testing::GoldenRatioRng rng;
  robot.BindRng(rng);
  robot.StartEpisode();
  EXPECT_EQ(robot.CurrentState()[0], KimurasRobot::kStartArc0);
  EXPECT_EQ(robot.CurrentState()[1], KimurasRobot::kStartArc1);
  int steps_that_moved_the_body = 0;
  for (const testing::GoldenStep& golden : trace.steps) {
    const double distance_before = robot.Distance();
    const double reward = Step(robot, static_cast<int>(golden.action.at(0)));
    const double moved = robot.Distance() - distance_before;
    steps_that_moved_the_body += moved != 0;
    EXPECT_NEAR(reward, golden.reward + moved, 1e-12) << "t=" << golden.t;
    for (int i = 0; i < 2; ++i) EXPECT_TRUE(CloseTo(robot.CurrentState()[i], golden.state[i])) << "t=" << golden.t;
  }
  // The trace's arm reaches the ground at t = 10 (arc0 = -4), so the fix shows in it.
  EXPECT_GT(steps_that_moved_the_body, 0);
}

// A gait (lift and reach, lower, pull back twice) moves the body forward about 1.4 units a step, and
// only the fixed reward says so.
TEST(KimurasRobotTest, CrawlingGaitIsRewardedOnlyWhenFixed) {
  const int gait[] = {3, 1, 0, 0};
  for (const char* mode : {"fixed", "dotrl"}) {
    KimurasRobot robot;
    Set(robot, "compatibility", mode);
    SeededRng rng(4, "environment");
    robot.BindRng(rng);
    robot.StartEpisode();
    double total = 0;
    for (int t = 0; t < 200; ++t) total += Step(robot, gait[t % 4]);
    EXPECT_GT(robot.Distance(), 200.0) << mode;
    if (std::string(mode) == "fixed") {
      EXPECT_GT(total, 200.0);
    } else {
      EXPECT_LE(total, 0.0);  // penalties only (§8 #6)
    }
  }
}

TEST(KimurasRobotTest, DescribesFourActionsAndRefusesOthers) {
  KimurasRobot robot;
  SeededRng rng(1, "environment");
  robot.BindRng(rng);
  robot.StartEpisode();
  const auto description = robot.Description();
  EXPECT_EQ(description.action.dimensions.at(0).min, 0);
  EXPECT_EQ(description.action.dimensions.at(0).max, 3);
  EXPECT_THROW(Step(robot, 4), std::runtime_error);  // dotRL described 4 and crashed on it (§8 #7)
  EXPECT_THROW(Step(robot, -1), std::runtime_error);
  EXPECT_NO_THROW(Step(robot, 3));
}

TEST(KimurasRobotTest, RandomRunsStayInsideTheDescription) {
  KimurasRobot robot;
  SeededRng rng(7, "environment"), policy(7, "agent");
  robot.BindRng(rng);
  robot.StartEpisode();
  const auto d = robot.Description();
  for (int t = 0; t < 100000; ++t) {
    if (t % 1000 == 0) robot.StartEpisode();
    const double reward = Step(robot, policy.NextInt(4));
    ASSERT_TRUE(reward >= *d.reward.min && reward <= *d.reward.max) << "t=" << t << " reward " << reward;
    for (int i = 0; i < 2; ++i) {
      const double s = robot.CurrentState()[i];
      ASSERT_TRUE(s >= *d.state.dimensions[i].min && s <= *d.state.dimensions[i].max) << "t=" << t << " s" << i << " " << s;
    }
    ASSERT_FALSE(robot.CurrentState().IsTerminal());
  }
}

// Both joints pushed into their lower limits: nothing moves, the no-move penalty applies.
TEST(KimurasRobotTest, PushingIntoTheLimitsPaysTheNoMovePenalty) {
  KimurasRobot robot;
  SeededRng rng(2, "environment");
  robot.BindRng(rng);
  robot.StartEpisode();
  for (int t = 0; t < 20; ++t) Step(robot, 0);
  EXPECT_EQ(robot.Arc0(), KimurasRobot::kMinArc0);
  EXPECT_EQ(robot.Arc1(), KimurasRobot::kMinArc1);
  const double reward = Step(robot, 0);
  EXPECT_LE(reward, -1.0);
  EXPECT_GE(reward, -1.0 - 0.8);
}

}  // namespace
}  // namespace rlbridge
