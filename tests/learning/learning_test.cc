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
  ExpectLearnsBeyondRandom(
      {.agent = "actor-critic", .environment = "grid", .parameters = {}, .runs = 5, .episodes = 400, .last_episodes = 50});
}

// Step sizes 0.003 for both networks (the defaults, dotRL's 0.1, drive the actor, within a few hundred
// episodes, to always pushing +5 N: the cart leaves the track at step 11, return -108, which
// beats a random agent's -134 without swinging anything up). discount 0.95 and lambda 0.5 are the
// defaults; episodes of 200 steps (20 s). Seen (seeds 1-5, 7 s in Release): mean return -145 at
// episode 1, 18 at 750, 96 at 1500, 128 at 2250, 119 at 3000; last 300 episodes 122.5 ± 7.5
// (115..131 per run), ~199 steps each; random -136.0 ± 1.3. It is swing-up and balance: in seed 1's
// last 300 episodes (env.pole_angle reported every step) the pole is first within 26° of upright
// at step 26 (median), 71 % of all steps are within 26°, and the median longest such stretch is
// 114 steps (11 s).
TEST(Learning, NeuralActorCriticSwingsUpAndBalancesTheCartPole) {
  ExpectLearnsBeyondRandom({.agent = "actor-critic",
                            .environment = "cart-pole-swing-up",
                            .parameters = {{"agent.a_step_size", "0.003"},
                                           {"agent.v_step_size", "0.003"},
                                           {"experiment.steps_per_episode", "200"}},
                            .runs = 5,
                            .episodes = 3000,
                            .last_episodes = 300});
}

// Reward -1 a step, so the return is minus the episode's length. Small actor steps (0.003, critic
// 0.01) and discount 0.99 (a horizon of ~100 steps; 0.95's ~20 cannot see the goal from the
// valley); with the defaults (0.1 steps, discount 0.95) no run reaches the goal after its first
// episode, and a sharper policy (radius 0.3, or max_theta 3) fails likewise. Episodes are cut at 5000 steps, so
// even the first ones (and a random agent's) reach the goal now and then. 500 episodes: at 1000 one
// run of five (seeds 1-5) fell back to ~4000 steps. Seen (seeds 1-5, 11 s in Release): mean return
// -2986 at episode 1, -1937 at 125, -1287 at 250, -1134 at 375; last 50 episodes -982 ± 222
// (-772..-1217 per run); random -4875 ± 82 (most of its episodes hit the limit). Seeds 6-10: -995.
TEST(Learning, NeuralActorCriticDrivesTheMountainCarToTheGoal) {
  ExpectLearnsBeyondRandom({.agent = "actor-critic",
                            .environment = "mountain-car",
                            .parameters = {{"agent.a_step_size", "0.003"},
                                           {"agent.v_step_size", "0.01"},
                                           {"agent.discount", "0.99"},
                                           {"experiment.steps_per_episode", "5000"}},
                            .runs = 5,
                            .episodes = 500,
                            .last_episodes = 50});
}

// Both step sizes 0.001 (the defaults, dotRL's 0.003, learn, then crashes the arm again in some runs: seeds
// 1-5 after 500 episodes ranged from -120 to +40); the other parameters are the defaults (discount
// 0.95, exploration noise 2 in the policy's units), episodes of 100 steps (5 s). 800 episodes: at
// 500 one run of seeds 6-10 still crashed (-84). Seen (seeds 1-5, 3 s in Release): mean return -122
// at episode 1, -30 at 200, 20 at 400, 45 at 600, 53 at 800; last 80 episodes 80.7 ± 68.1 (20..163
// per run, ~97 steps each: the arm no longer hits the rig); random -101.6 ± 1.7, crashing after ~13
// steps. Seeds 6-10: 74.
TEST(Learning, GaussianActorCriticLiftsTheWeightWithoutCrashing) {
  ExpectLearnsBeyondRandom({.agent = "actor-critic",
                            .environment = "robot-weightlifting",
                            .parameters = {{"agent.actor_step_size", "0.001"},
                                           {"agent.critic_step_size", "0.001"},
                                           {"experiment.steps_per_episode", "100"}},
                            .runs = 5,
                            .episodes = 800,
                            .last_episodes = 80});
}

}  // namespace
}  // namespace rlbridge::testing
