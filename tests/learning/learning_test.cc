// Each agent learns its benchmark: with fixed seeds and several runs, the mean return of its last
// episodes beats a random agent's on the same environment by a margin that both 95 % intervals
// exclude (the intervals do not overlap). The curves' numbers are printed for the README.
#include <gtest/gtest.h>

#include <cstdio>

#include "tests/learning/learning_curve.h"

namespace rlbridge::testing {
namespace {

// Prints the mean curve at a few episodes, e.g. "q-learning on grid: ep 1 -190.2 | ep 50 ...".
void PrintCurve(const LearningSetting& setting, const LearningOutcome& outcome) {
  const std::vector<double> curve = outcome.MeanCurve();
  std::printf("%s on %s (%d runs):", setting.agent.c_str(), setting.environment.c_str(), setting.runs);
  const std::size_t points = 5;
  for (std::size_t i = 0; i < points && !curve.empty(); ++i) {
    const std::size_t e = i * (curve.size() - 1) / (points - 1);
    std::printf(" | ep %zu %.2f", e + 1, curve[e]);
  }
  std::printf(" | last %d: %s\n", setting.last_episodes, Describe(outcome).c_str());
}

void ExpectLearnsBeyondRandom(const LearningSetting& setting) {
  LearningSetting baseline = setting;
  baseline.agent = "random";
  baseline.parameters.clear();
  for (const auto& [path, value] : setting.parameters)
    if (path.rfind("agent.", 0) != 0) baseline.parameters.emplace_back(path, value);
  const LearningOutcome learned = RunLearning(setting);
  const LearningOutcome random = RunLearning(baseline);
  PrintCurve(setting, learned);
  PrintCurve(baseline, random);
  EXPECT_GT(learned.score.low(), random.score.high())
      << setting.agent << ": " << Describe(learned) << "; random: " << Describe(random);
}

TEST(Learning, QLearningSolvesTheCichoszGrid) {
  ExpectLearnsBeyondRandom({.agent = "q-learning",
                            .environment = "grid",
                            .parameters = {{"env.grid_type", "cichosz-phd"}},
                            .runs = 5,
                            .episodes = 300,
                            .last_episodes = 20});
}

// Episodes are cut at 500 steps, dotRL's default; the grid's random start (simple map).
TEST(Learning, TabularActorCriticSolvesTheGrid) {
  ExpectLearnsBeyondRandom({.agent = "actor-critic", .environment = "grid", .runs = 5, .episodes = 400, .last_episodes = 50});
}

}  // namespace
}  // namespace rlbridge::testing
