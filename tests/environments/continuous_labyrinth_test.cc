#include "environments/continuous_labyrinth.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/rng.h"
#include "tests/core/scripted_rng.h"
#include "tests/environments/golden_trace.h"

namespace rlbridge {
namespace {

using testing::CloseTo;
using L = ContinuousLabyrinth;

void Set(L& labyrinth, const char* name, const char* value) {
  labyrinth.Parameters().Resolve(name, "continuous-labyrinth").SetText(value);
  labyrinth.ParametersChanged();
}

double Step(L& labyrinth, int action) { return labyrinth.PerformAction(Action<int>{action}); }

void ExpectState(const State<double>& state, const std::vector<double>& golden, int t) {
  ASSERT_EQ(golden.size(), static_cast<std::size_t>(L::kObservationSize)) << "t=" << t;
  for (int i = 0; i < L::kObservationSize; ++i) EXPECT_TRUE(CloseTo(state[i], golden[i])) << "t=" << t << " s" << i;
}

// The trace stays clear of the walls, so both wall tests give it.
TEST(ContinuousLabyrinthTest, ReproducesTheGoldenTraceInBothModes) {
  testing::GoldenTrace trace;
  RLBRIDGE_LOAD_GOLDEN("ContinuousLabyrinth SeqRandom, actions 2,1,0,3 cycling", trace);
  for (const char* mode : {"fixed", "dotrl"}) {
    SCOPED_TRACE(mode);
    L labyrinth;
    Set(labyrinth, "compatibility", mode);
    testing::GoldenRatioRng rng;
    labyrinth.BindRng(rng);
    labyrinth.StartEpisode();
    ExpectState(labyrinth.CurrentState(), trace.s0, 0);
    double sum = 0;
    for (const testing::GoldenStep& golden : trace.steps) {
      const double reward = Step(labyrinth, static_cast<int>(golden.action.at(0)));
      sum += reward;
      EXPECT_EQ(reward, golden.reward) << "t=" << golden.t;
      EXPECT_EQ(sum, golden.sum) << "t=" << golden.t;
      EXPECT_EQ(labyrinth.CurrentState().IsTerminal(), golden.terminal) << "t=" << golden.t;
      ExpectState(labyrinth.CurrentState(), golden.state, golden.t);
    }
  }
}

// dotRL tested the wall against the old position: from (2.2, 0.6) a step of (0.9, 0.9) crosses
// x = 3 at y = 1.5, inside the wall, but started below its end (y < 1).
TEST(ContinuousLabyrinthTest, DiagonalMovePastAWallsEndIsBlockedOnlyWhenFixed) {
  for (const char* mode : {"fixed", "dotrl"}) {
    L labyrinth;
    Set(labyrinth, "compatibility", mode);
    labyrinth.PlaceAt(2.2, 0.6, 0.9, 0.8);  // action 1 adds 0.1 to vy
    const double reward = Step(labyrinth, 1);
    if (std::string(mode) == "fixed") {
      EXPECT_EQ(reward, L::kBumpReward);
      EXPECT_EQ(labyrinth.X(), 2.2);
      EXPECT_EQ(labyrinth.CurrentState()[2], 0);
    } else {
      EXPECT_EQ(reward, L::kStepReward);
      EXPECT_NEAR(labyrinth.X(), 3.1, 1e-12);  // through the wall
    }
  }
}

TEST(ContinuousLabyrinthTest, LeavingTheSquareIsUndoneAndPaysTheBump) {
  L labyrinth;
  labyrinth.PlaceAt(9.5, 5, 0.9, 0);
  EXPECT_EQ(Step(labyrinth, 2), L::kBumpReward);
  EXPECT_EQ(labyrinth.X(), 9.5);
  EXPECT_EQ(labyrinth.CurrentState()[2], 0);
}

TEST(ContinuousLabyrinthTest, ReachingTheGoalEndsTheEpisodeWithTheGoalReward) {
  L labyrinth;
  labyrinth.PlaceAt(7.9, 8, 0, 0);
  EXPECT_EQ(Step(labyrinth, 2), L::kGoalReward);  // vx = 0.1: x = 8.0
  EXPECT_TRUE(labyrinth.CurrentState().IsTerminal());
}

// 10^5 random steps: every observation inside the description, no NaN, no move through a wall.
TEST(ContinuousLabyrinthTest, RandomRunsNeverCrossAWallAndStayInsideTheDescription) {
  L labyrinth;
  SeededRng rng(3, "environment"), policy(3, "agent");
  labyrinth.BindRng(rng);
  labyrinth.StartEpisode();
  const auto d = labyrinth.Description();
  int bumps = 0;
  for (int t = 0; t < 100000; ++t) {
    if (labyrinth.CurrentState().IsTerminal() || t % 500 == 0) labyrinth.StartEpisode();
    const double x0 = labyrinth.X(), y0 = labyrinth.Y();
    const double reward = Step(labyrinth, policy.NextInt(4));
    bumps += reward == L::kBumpReward;
    ASSERT_FALSE(L::MoveMeetsWall(x0, y0, labyrinth.X(), labyrinth.Y()))
        << "t=" << t << ": (" << x0 << ", " << y0 << ") -> (" << labyrinth.X() << ", " << labyrinth.Y() << ")";
    ASSERT_TRUE(reward >= *d.reward.min && reward <= *d.reward.max);
    for (int i = 0; i < L::kObservationSize; ++i) {
      const double s = labyrinth.CurrentState()[i];
      ASSERT_TRUE(s >= *d.state.dimensions[i].min && s <= *d.state.dimensions[i].max) << "t=" << t << " s" << i << " " << s;
    }
  }
  EXPECT_GT(bumps, 0);  // the run did meet walls and edges
}

// Once ../shared exists, a section that is not there is an error (the golden tests then fail).
TEST(GoldenTraceReaderTest, AMissingSectionIsAnError) {
  RLBRIDGE_SKIP_WITHOUT_SHARED(testing::SharedPath("golden"));
  testing::GoldenTrace trace;
  EXPECT_NE(testing::LoadGoldenTrace("NoSuchEnvironment", trace), "");
}

TEST(ContinuousLabyrinthTest, RefusesActionsOutsideTheFourMoves) {
  L labyrinth;
  EXPECT_THROW(Step(labyrinth, 4), std::runtime_error);
  EXPECT_THROW(Step(labyrinth, -1), std::runtime_error);
}

}  // namespace
}  // namespace rlbridge
