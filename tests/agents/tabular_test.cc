// The tabular layout and policies (agents/tools/tabular_space.h, tabular_policy.h) and the tabular
// agents on multi-dimensional and very large int spaces.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <climits>
#include <string>

#include "agents/q_learning.h"
#include "agents/sarsa.h"
#include "agents/tabular_actor_critic.h"
#include "agents/tools/tabular_policy.h"
#include "agents/tools/tabular_space.h"
#include "tests/core/scripted_rng.h"

namespace rlbridge {
namespace {

using ::testing::HasSubstr;

std::string ErrorOf(const std::function<void()>& action) {
  try {
    action();
  } catch (const std::exception& error) {
    return error.what();
  }
  return "no error";
}

SpaceDescription<int> Ranges(std::vector<std::pair<int, int>> ranges) {
  SpaceDescription<int> space;
  for (auto [min, max] : ranges) space.dimensions.push_back({.min = min, .max = max});
  return space;
}

TEST(StateIndexerTest, IndexesByMixedRadixFirstDimensionMostSignificant) {
  StateIndexer indexer;
  indexer.Describe(Ranges({{-1, 1}, {10, 13}}), 1, "test");
  EXPECT_EQ(indexer.StateCount(), 12);
  EXPECT_EQ(indexer.Index(State<int>{-1, 10}), 0);
  EXPECT_EQ(indexer.Index(State<int>{-1, 13}), 3);
  EXPECT_EQ(indexer.Index(State<int>{0, 10}), 4);
  EXPECT_EQ(indexer.Index(State<int>{1, 13}), 11);
}

TEST(StateIndexerTest, OutsideStateNamesTheDimensionAndItsRange) {
  StateIndexer indexer;
  indexer.Describe(Ranges({{0, 2}, {0, 3}}), 1, "q-learning");
  EXPECT_EQ(ErrorOf([&] { indexer.Index(State<int>{1, 4}); }),
            "q-learning: state dimension 1 is 4, outside the described range [0, 3]");
  EXPECT_EQ(ErrorOf([&] { indexer.Index(State<int>{1}); }),
            "q-learning: a state with 1 dimensions, the environment described 2");
}

TEST(StateIndexerTest, RefusesATableBeyondTheLimitSayingTheLimit) {
  StateIndexer indexer;
  const std::string error = ErrorOf([&] { indexer.Describe(Ranges({{0, 9999}, {0, 9999}}), 4, "sarsa"); });
  EXPECT_THAT(error, HasSubstr("sarsa: a table over the described states (10000 x 10000 values) with 4 cells per state"));
  EXPECT_THAT(error, HasSubstr("exceeds the limit of 67108864 cells (2^26)"));
  indexer.Describe(Ranges({{0, 4095}, {0, 4095}}), 4, "sarsa");  // exactly 2^26 cells fits
  EXPECT_EQ(indexer.StateCount(), 4096 * 4096);
}

TEST(StateIndexerTest, CountsAFullInt32RangeWithoutOverflow) {
  EXPECT_EQ(ValueCount(Ranges({{INT_MIN, INT_MAX}}), 0, "test"), std::int64_t{1} << 32);
  StateIndexer indexer;
  EXPECT_THAT(ErrorOf([&] { indexer.Describe(Ranges({{INT_MIN, INT_MAX}}), 2, "q-learning"); }),
              HasSubstr("(4294967296 values)"));
  indexer.Describe(Ranges({{INT_MIN, INT_MIN + 9}}), 2, "q-learning");
  EXPECT_EQ(indexer.Index(State<int>{INT_MIN}), 0);
  EXPECT_EQ(indexer.Index(State<int>{INT_MIN + 9}), 9);
}

TEST(TabularPolicyTest, GreedyBreaksTiesTowardsTheLowestIndex) {
  const double q[] = {1, 3, 3, 2};
  EXPECT_EQ(GreedyIndex(q), 1);
}

TEST(TabularPolicyTest, EpsilonGreedyDrawsOnceWhenExploitingAndTwiceWhenExploring) {
  const double q[] = {0, 5, 1};
  testing::GoldenRatioRng rng;  // u1 = 0.618, u2 = 0.236, u3 = 0.854
  EXPECT_EQ(EpsilonGreedyIndex(q, 0.5, rng), 1);  // u1 ≥ ε: greedy
  EXPECT_EQ(EpsilonGreedyIndex(q, 0.5, rng), 2);  // u2 < ε: floor(u3 · 3) = 2
}

TEST(TabularPolicyTest, BoltzmannWithZeroTemperatureIsGreedyWithoutADraw) {
  const double q[] = {0, 5, 1};
  testing::GoldenRatioRng rng, untouched;
  EXPECT_EQ(BoltzmannIndex(q, 0, rng), 1);
  EXPECT_EQ(rng.NextDouble(), untouched.NextDouble());
}

// A 3 x 4 grid as two state dimensions (x, y): every state gets its own row.
TEST(TabularAgentsTest, QLearningLearnsPerStateOfATwoDimensionalSpace) {
  QLearning agent;
  EnvironmentDescription<int, int> description;
  description.state = Ranges({{0, 2}, {0, 3}});
  description.action = Ranges({{0, 1}});
  description.discount = 0.9;
  agent.ExperimentStarted(description);
  agent.Learn({State<int>{2, 3}, Action<int>{1}, State<int>{0, 0}, 1.0});
  EXPECT_DOUBLE_EQ(agent.SumOfQ(), 0.1);
  agent.Learn({State<int>{0, 0}, Action<int>{0}, State<int>{2, 3}, 0.0});  // bootstraps from Q((2,3), 1)
  EXPECT_DOUBLE_EQ(agent.SumOfQ(), 0.1 + 0.1 * 0.9 * 0.1);
}

TEST(TabularAgentsTest, EachTabularAgentRefusesAnOversizedTableAtExperimentStarted) {
  EnvironmentDescription<int, int> description;
  description.state = Ranges({{INT_MIN, INT_MAX}});
  description.action = Ranges({{0, 1}});
  QLearning q;
  Sarsa sarsa;
  TabularActorCritic actor_critic;
  EXPECT_THAT(ErrorOf([&] { q.ExperimentStarted(description); }), HasSubstr("q-learning: a table over"));
  EXPECT_THAT(ErrorOf([&] { sarsa.ExperimentStarted(description); }), HasSubstr("sarsa: a table over"));
  EXPECT_THAT(ErrorOf([&] { actor_critic.ExperimentStarted(description); }), HasSubstr("actor-critic: a table over"));
}

}  // namespace
}  // namespace rlbridge
