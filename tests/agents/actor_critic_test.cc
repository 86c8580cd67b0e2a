// The three actor-critic agents (COMPONENTS.md §5.3–§5.5): update rules, descriptions they accept
// or refuse, and dotRL's quirks as decided (§8 #23–#28).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>

#include "agents/gaussian_actor_critic.h"
#include "agents/neural_actor_critic.h"
#include "agents/tabular_actor_critic.h"
#include "agents/tools/samplers.h"
#include "core/experiment.h"
#include "core/registry.h"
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

EnvironmentDescription<int, int> OneStateThreeActions() {
  EnvironmentDescription<int, int> description;
  description.state.dimensions = {{.min = 0, .max = 1}};
  description.action.dimensions = {{.min = 0, .max = 2}};
  return description;
}

TEST(TabularActorCriticTest, RegisteredForEveryProblemTypeAsActorCritic) {
  EXPECT_EQ(Registry::Instance().Find(ComponentKind::kAgent, "actor-critic").size(), 3u);
  EXPECT_NE(dynamic_cast<TabularActorCritic*>(Registry::Instance().MakeAgent<int, int>("actor-critic").get()), nullptr);
}

// From μ = 0: p_i = 1/3, δ = r = 1 (V = 0, terminal); μ(s,a) += 0.5·(2/3), the others −0.5·(1/3).
TEST(TabularActorCriticTest, ActorMovesEveryActionsPreferenceAndCriticMovesV) {
  TabularActorCritic agent;
  agent.ExperimentStarted(OneStateThreeActions());
  State<int> terminal{1};
  terminal.SetTerminal(true);
  agent.Learn({State<int>{0}, Action<int>{1}, terminal, 1.0});
  const auto mu = agent.Preferences(State<int>{0});
  EXPECT_DOUBLE_EQ(mu[0], -0.5 / 3);
  EXPECT_DOUBLE_EQ(mu[1], 0.5 * 2 / 3);
  EXPECT_DOUBLE_EQ(mu[2], -0.5 / 3);
  EXPECT_DOUBLE_EQ(agent.V(State<int>{0}), 0.5);
}

TEST(TabularActorCriticTest, DotRLsLoopBoundOnlyReachesActionZeroFromZeroPreferences) {
  TabularActorCritic agent;
  agent.Parameters().Resolve("dotrl_actor_loop", "test").SetText("true");
  agent.ExperimentStarted(OneStateThreeActions());
  State<int> terminal{1};
  terminal.SetTerminal(true);
  agent.Learn({State<int>{0}, Action<int>{1}, terminal, 1.0});
  const auto mu = agent.Preferences(State<int>{0});
  EXPECT_DOUBLE_EQ(mu[0], -0.5 / 3);  // i = 0 < exp(0) = 1; then i = 1 < exp(0) fails
  EXPECT_EQ(mu[1], 0);
  EXPECT_EQ(mu[2], 0);
}

TEST(TabularActorCriticTest, PreferencesAreClippedToMaxMu) {
  TabularActorCritic agent;
  agent.Parameters().Resolve("max_mu", "test").SetText("0.1");
  agent.ExperimentStarted(OneStateThreeActions());
  agent.Learn({State<int>{0}, Action<int>{2}, State<int>{1}, 10.0});
  const auto mu = agent.Preferences(State<int>{0});
  EXPECT_EQ(mu[2], 0.1);
  EXPECT_EQ(mu[0], -0.1);
}

TEST(TabularActorCriticTest, ActsInTheDescribedActionRangeWithOneDimension) {
  TabularActorCritic agent;
  EnvironmentDescription<int, int> description = OneStateThreeActions();
  description.action.dimensions = {{.min = 5, .max = 7}};
  agent.ExperimentStarted(description);
  testing::GoldenRatioRng rng;
  agent.BindRng(rng);
  for (int i = 0; i < 20; ++i) {
    const Action<int>& action = agent.GetActionWhenLearning(State<int>{0});
    ASSERT_EQ(action.Dimensionality(), 1u);  // dotRL's had one element per action (§8 #24)
    EXPECT_GE(action[0], 5);
    EXPECT_LE(action[0], 7);
  }
}

struct PreferenceCounts {
  int nonzero = 0;
  int nonzero_for_action_0 = 0;
};

// The harness of golden/tabular_actorcritic_check.txt, as far as the file tells: Grid (Simple map,
// dotRL's start draw), scripted streams, 2000 steps of dotRL's lazy loop without a step limit. The
// count alone is a weak check (other limits give 43 or 50), so the test asserts both numbers.
PreferenceCounts RunOnTheGrid(bool dotrl_actor_loop) {
  auto runner = MakeExperiment("actor-critic", "grid",
                               {.parameters = {{"experiment.total_steps", "2000"},
                                               {"experiment.episodes", "0"},
                                               {"experiment.steps_per_episode", "0"},
                                               {"experiment.lazy_episode_end", "true"},
                                               {"environment.start_draw", "dotrl"},
                                               {"agent.dotrl_actor_loop", dotrl_actor_loop ? "true" : "false"}},
                                .rng_factory = testing::GoldenRatioRngFactory()});
  auto& experiment = dynamic_cast<Experiment<int, int>&>(*runner);
  EXPECT_EQ(experiment.Run().outcome, RunResult::Outcome::kCompleted);
  const auto mu = dynamic_cast<TabularActorCritic&>(experiment.GetAgent()).AllPreferences();
  PreferenceCounts counts;
  for (std::size_t k = 0; k < mu.size(); ++k) {
    if (mu[k] == 0) continue;
    ++counts.nonzero;
    if (k % 4 == 0) ++counts.nonzero_for_action_0;
  }
  return counts;
}

std::optional<PreferenceCounts> ReadCheck() {
  std::ifstream file(std::filesystem::path(RLBRIDGE_SHARED_DIR) / "golden" / "tabular_actorcritic_check.txt");
  std::string text((std::istreambuf_iterator<char>(file)), {});
  std::smatch match;
  if (!std::regex_search(text, match, std::regex(R"(nonzero mu entries=(\d+) of which action-0 entries=(\d+))")))
    return std::nullopt;
  return PreferenceCounts{std::stoi(match[1]), std::stoi(match[2])};
}

TEST(TabularActorCriticTest, DotRLsLoopBoundReproducesTheCheckOfTheOriginal) {
  auto check = ReadCheck();
  if (!check) GTEST_SKIP() << "tabular_actorcritic_check.txt not found under " << RLBRIDGE_SHARED_DIR << "/golden";
  const PreferenceCounts counts = RunOnTheGrid(true);
  EXPECT_EQ(counts.nonzero, check->nonzero);
  EXPECT_EQ(counts.nonzero_for_action_0, check->nonzero_for_action_0);
}

TEST(TabularActorCriticTest, FixedLoopLearnsPreferencesForEveryAction) {
  const PreferenceCounts counts = RunOnTheGrid(false);
  EXPECT_GT(counts.nonzero, counts.nonzero_for_action_0 * 2);
}

EnvironmentDescription<double, int> TwoDimensionsFourActions(bool statistics) {
  EnvironmentDescription<double, int> description;
  for (int i = 0; i < 2; ++i) {
    DimensionDescription<double> d{.min = -2.0, .max = 2.0};
    if (statistics) d.average = 0.5, d.standard_deviation = 1.0;
    description.state.dimensions.push_back(d);
  }
  description.action.dimensions = {{.min = 1, .max = 4}};
  return description;
}

TEST(NeuralActorCriticTest, BuildsDotRLsDefaultNetworks) {
  NeuralActorCritic agent;
  testing::GoldenRatioRng rng;
  agent.BindRng(rng);
  agent.ExperimentStarted(TwoDimensionsFourActions(true));
  EXPECT_EQ(agent.Actor().WeightCount(), 20 * 3 + 4 * 21);
  EXPECT_EQ(agent.Critic().WeightCount(), 50 * 3 + 51);
  const double s[] = {0.3, -0.1};
  EXPECT_TRUE(agent.Actor().Forward(s).isZero(0));  // output layers start at 0 (§3.1)
}

// §8 #27: dotRL threw on a description without averages; here the bounds stand in for them.
TEST(NeuralActorCriticTest, NormalisesByTheBoundsWhenTheDescriptionHasNoStatistics) {
  NeuralActorCritic with_bounds, with_statistics;
  testing::GoldenRatioRng rng;
  with_bounds.BindRng(rng);
  with_bounds.ExperimentStarted(TwoDimensionsFourActions(false));
  Eigen::VectorXd w(with_bounds.Critic().WeightCount());
  for (Eigen::Index k = 0; k < w.size(); ++k) w[k] = 0.3 * std::sin(static_cast<double>(k + 1));
  with_bounds.Critic().SetWeights(w);
  // The bounds ±2 map onto ±1: the state (2, −2) is the normalised input (1, −1).
  MultilayerPerceptron reference = MultilayerPerceptron::OneHiddenLayer(2, 50, 1);
  reference.SetWeights(w);
  const double s[] = {2, -2}, normalised[] = {1, -1};
  EXPECT_EQ(with_bounds.Critic().Forward(s)[0], reference.Forward(normalised)[0]);
}

TEST(NeuralActorCriticTest, RefusesADimensionWithNeitherStatisticsNorFiniteBounds) {
  NeuralActorCritic agent;
  testing::GoldenRatioRng rng;
  agent.BindRng(rng);
  EnvironmentDescription<double, int> description = TwoDimensionsFourActions(false);
  description.state.dimensions[1].max = std::nullopt;
  EXPECT_THAT(ErrorOf([&] { agent.ExperimentStarted(description); }),
              HasSubstr("actor-critic normalises its network inputs by each state dimension's average and standard "
                        "deviation (or else by finite bounds); dimension 1"));
}

TEST(NeuralActorCriticTest, ActsWithinTheDescribedActionRange) {
  NeuralActorCritic agent;
  testing::GoldenRatioRng rng;
  agent.BindRng(rng);
  agent.ExperimentStarted(TwoDimensionsFourActions(true));
  State<double> s{0.1, 0.2};
  std::set<int> seen;
  for (int i = 0; i < 50; ++i) seen.insert(agent.GetActionWhenLearning(s).SingleValue());
  EXPECT_EQ(seen, (std::set<int>{1, 2, 3, 4}));  // θ = 0: uniform over the four actions
  EXPECT_EQ(agent.GetActionWhenNotLearning(s).SingleValue(), 1);  // all tied: the first
}

// One learning step with a reward raises V(s) and the probability of the action taken.
TEST(NeuralActorCriticTest, RewardedActionBecomesMoreLikelyAndVRises) {
  NeuralActorCritic agent;
  testing::GoldenRatioRng rng;
  agent.BindRng(rng);
  agent.ExperimentStarted(TwoDimensionsFourActions(true));
  State<double> s{0.1, 0.2}, next{0.3, 0.2};
  next.SetTerminal(true);
  agent.EpisodeStarted(s);
  const int a = agent.GetActionWhenLearning(s).SingleValue();
  agent.Learn({s, Action<int>{a}, next, 1.0});
  const Eigen::VectorXd theta = agent.Actor().Forward(s.Values());
  for (int i = 0; i < 4; ++i)
    if (i != a - 1) {
      EXPECT_GT(theta[a - 1], theta[i]);
    }
  EXPECT_GT(agent.Critic().Forward(s.Values())[0], 0);
}

// §8 #28: the two penalty gradients give different weights once an output is beyond max_theta.
TEST(NeuralActorCriticTest, PenaltyGradientChoiceMattersOnlyBeyondMaxTheta) {
  auto run = [](const char* choice, double max_theta) {
    NeuralActorCritic agent;
    agent.Parameters().Resolve("penalty_gradient", "test").SetText(choice);
    agent.Parameters().Resolve("max_theta", "test").SetText(std::to_string(max_theta));
    testing::GoldenRatioRng rng;
    agent.BindRng(rng);
    agent.ExperimentStarted(TwoDimensionsFourActions(true));
    Eigen::VectorXd w(agent.Actor().WeightCount());
    for (Eigen::Index k = 0; k < w.size(); ++k) w[k] = 0.3 * std::sin(static_cast<double>(k + 1));
    agent.Actor().SetWeights(w);
    State<double> s{0.1, 0.2}, next{0.3, 0.2};
    agent.EpisodeStarted(s);
    agent.Learn({s, agent.GetActionWhenLearning(s), next, -1.0});
    return Eigen::VectorXd(agent.Actor().Weights());
  };
  EXPECT_EQ(run("dotrl", 100), run("consistent", 100));
  EXPECT_NE(run("dotrl", 0), run("consistent", 0));
}

EnvironmentDescription<double, double> ContinuousTask() {
  EnvironmentDescription<double, double> description;
  description.state.dimensions = {{.min = -1.0, .max = 1.0, .average = 0.0, .standard_deviation = 0.5}};
  description.action.dimensions = {{.min = 0.0, .max = 10.0}, {.min = -3.0, .max = 3.0}};
  return description;
}

// a = (μ + ξ)·scale + mid with μ = 0 for a fresh actor, scale = ½(max − min)/30 (§5.5).
TEST(GaussianActorCriticTest, ScalesTheNoisyActionIntoTheDescribedBounds) {
  GaussianActorCritic agent;
  testing::GoldenRatioRng init_rng, rng, reference;
  agent.BindRng(init_rng);
  agent.ExperimentStarted(ContinuousTask());
  agent.BindRng(rng);  // a fresh stream after the networks' initial draws
  const Action<double>& a = agent.GetActionWhenLearning(State<double>{0.2});
  const double xi0 = SampleFromNormal(reference, 0, 2), xi1 = SampleFromNormal(reference, 0, 2);
  EXPECT_DOUBLE_EQ(a[0], xi0 * (5.0 / 30) + 5);
  EXPECT_DOUBLE_EQ(a[1], xi1 * (3.0 / 30) + 0);
  const Action<double>& greedy = agent.GetActionWhenNotLearning(State<double>{0.2});
  EXPECT_EQ(greedy[0], 5);
  EXPECT_EQ(greedy[1], 0);
}

// A positive TD error moves μ(s) towards the action taken.
TEST(GaussianActorCriticTest, RewardMovesTheMeanTowardsTheActionTaken) {
  GaussianActorCritic agent;
  agent.Parameters().Resolve("actor_step_size", "test").SetText("0.1");
  testing::GoldenRatioRng rng;
  agent.BindRng(rng);
  agent.ExperimentStarted(ContinuousTask());
  State<double> s{0.2}, next{0.1};
  next.SetTerminal(true);
  agent.EpisodeStarted(s);
  const Action<double> a = agent.GetActionWhenLearning(s);
  agent.Learn({s, a, next, 1.0});
  const Action<double>& mean = agent.GetActionWhenNotLearning(s);
  EXPECT_EQ(mean[0] > 5, a[0] > 5);
  EXPECT_EQ(mean[1] > 0, a[1] > 0);
}

TEST(GaussianActorCriticTest, RefusesUnboundedActions) {
  GaussianActorCritic agent;
  testing::GoldenRatioRng rng;
  agent.BindRng(rng);
  EnvironmentDescription<double, double> description = ContinuousTask();
  description.action.dimensions[1].max = std::nullopt;
  EXPECT_THAT(ErrorOf([&] { agent.ExperimentStarted(description); }),
              HasSubstr("actor-critic needs the maximum of dimension 1"));
}

}  // namespace
}  // namespace rlbridge
