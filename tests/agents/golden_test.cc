// The neural actor-critics against the traces of dotRL's original code (golden/golden_traces.txt,
// COMPONENTS.md §7.4): scripted streams (u_k = fmod(k·0.6180339887498949, 1) per stream from k = 1),
// deterministic weights w_k = 0.3·sin(k + 1) right after ExperimentStarted, dotRL's lazy loop and
// the environments' dotRL integrators.
//
// Tolerance: 1e-9 relative (a weight sum relative to Σ|w|, see ExpectRelativelyNear). The
// arithmetic is dotRL's operation for operation except where it cannot be: Mono's sin/cos/atan/exp
// may differ from glibc's in the last bit (§7.4: sin(π) differs in the 5th digit of its 1e-16
// value), and Eigen's matrix-vector products sum a neuron's inputs in another order than dotRL's
// loop (~1e-16 relative per sum). Measured on this platform: the cart-pole returns agree to the
// last bit, the weights after 3 episodes to 2e-11 (the outputs they give, 6e-10: 1e-8 there), the
// weightlifting returns to 2e-15; the test prints the largest difference. Any change to the update rule moves the numbers by far more than
// 1e-9: the other penalty gradient (§8 #28) moves the third cart-pole return in the 4th digit.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "agents/gaussian_actor_critic.h"
#include "agents/neural_actor_critic.h"
#include "core/experiment.h"
#include "tests/core/scripted_rng.h"

namespace rlbridge {
namespace {

constexpr double kRelativeTolerance = 1e-9;

std::optional<std::vector<std::string>> GoldenSection(const std::string& heading, int lines) {
  std::ifstream file(std::filesystem::path(RLBRIDGE_SHARED_DIR) / "golden" / "golden_traces.txt");
  if (!file) return std::nullopt;
  std::string line;
  while (std::getline(file, line))
    if (line.rfind(heading, 0) == 0) {
      std::vector<std::string> section{line};
      for (int i = 0; i < lines && std::getline(file, line); ++i) section.push_back(line);
      return section;
    }
  return std::nullopt;
}

std::vector<std::pair<int, double>> EpisodesIn(const std::string& line) {
  std::vector<std::pair<int, double>> episodes;
  static const std::regex pair(R"(\((\d+),(-?[0-9.Ee+-]+)\))");
  for (auto it = std::sregex_iterator(line.begin(), line.end(), pair); it != std::sregex_iterator(); ++it)
    episodes.emplace_back(std::stoi((*it)[1]), std::stod((*it)[2]));
  return episodes;
}

double NumberAfter(const std::string& line, const std::string& key) {
  std::smatch match;
  if (!std::regex_search(line, match, std::regex(key + R"(=(-?[0-9.Ee+-]+))"))) return NAN;
  return std::stod(match[1]);
}

struct WeightStats {
  Eigen::Index count;
  double sum, sum_of_squares;
  double sum_of_magnitudes;  // the scale a rounding difference in the sum is relative to
};

WeightStats StatsOf(const Eigen::VectorXd& w) {
  double sum = 0, sum_sq = 0, sum_abs = 0;  // in index order, as the harness summed
  for (Eigen::Index k = 0; k < w.size(); ++k) sum += w[k], sum_sq += w[k] * w[k], sum_abs += std::abs(w[k]);
  return {w.size(), sum, sum_sq, sum_abs};
}

void SetSineWeights(MultilayerPerceptron& network) {
  Eigen::VectorXd w(network.WeightCount());
  for (Eigen::Index k = 0; k < w.size(); ++k) w[k] = 0.3 * std::sin(static_cast<double>(k + 1));
  network.SetWeights(w);
}

double worst_relative_error = 0;

// |actual − expected| ≤ 1e-9 · scale, the scale being max(1, |expected|) unless given: a sum of
// weights of both signs (the actor's Σw = −0.26 over weights up to 16) is compared relative to
// Σ|w|, since each weight carries its own rounding.
void ExpectRelativelyNear(double actual, double expected, const std::string& what, double scale = 0,
                          double tolerance = kRelativeTolerance) {
  const double error = std::abs(actual - expected) / std::max({1.0, std::abs(expected), scale});
  worst_relative_error = std::max(worst_relative_error, error);
  EXPECT_LE(error, tolerance) << what << ": " << actual << " vs dotRL's " << expected;
}

// After ExperimentStarted: the harness's deterministic weights, and a fresh scripted stream for the
// agent (the harness replaced the agent's samplers after ExperimentStarted, so the draws our
// networks' initialisation took from the agent's stream are not in its sequence).
template <class Agent>
struct GoldenSetup final : ExperimentObserver {
  Agent* agent = nullptr;
  const ReportedValues* values = nullptr;
  testing::GoldenRatioRng agent_stream;
  std::vector<std::pair<int, double>> episodes;
  Eigen::VectorXd actor_weights, critic_weights;  // when the last episode ended
  void ExperimentStarted() override {
    SetSineWeights(agent->Actor());
    SetSineWeights(agent->Critic());
    agent->BindRng(agent_stream);
  }
  void EpisodeEnded() override {
    episodes.emplace_back(static_cast<int>(*values->Find("episode_length")->read()),
                          *values->Find("episode_return")->read());
    actor_weights = agent->Actor().Weights();
    critic_weights = agent->Critic().Weights();
  }
};

template <class S, class A, class AgentType>
std::unique_ptr<ExperimentRunner> RunGolden(const std::string& environment,
                                            std::vector<std::pair<std::string, std::string>> parameters,
                                            GoldenSetup<AgentType>& setup) {
  parameters.emplace_back("experiment.lazy_episode_end", "true");
  auto runner = MakeExperiment("actor-critic", environment,
                               {.parameters = parameters, .rng_factory = testing::GoldenRatioRngFactory()});
  auto& experiment = dynamic_cast<Experiment<S, A>&>(*runner);
  setup.agent = &dynamic_cast<AgentType&>(experiment.GetAgent());
  setup.values = experiment.Source("experiment");
  ExperimentObserver* observers[] = {&setup};
  EXPECT_EQ(experiment.Run(observers).outcome, RunResult::Outcome::kCompleted);
  return runner;
}

const std::vector<std::pair<std::string, std::string>> kCartPole = {{"environment.integrator", "dotrl"}};

TEST(ActorCriticGoldenTest, DiscreteActionsOnCartPoleSwingUpReproduceThreeEpisodes) {
  auto golden = GoldenSection("== ActorCritic (cont. state, discrete action; defaults) on CartPoleSwingUp", 4);
  ASSERT_TRUE(!golden || golden->size() == 5u);
  if (!golden) GTEST_SKIP() << "golden trace not found under " << RLBRIDGE_SHARED_DIR << "/golden; skipping";
  const auto expected = EpisodesIn((*golden)[1]);
  ASSERT_EQ(expected.size(), 3u);
  auto parameters = kCartPole;
  parameters.insert(parameters.end(), {{"experiment.episodes", "3"}, {"experiment.steps_per_episode", "200"}});
  GoldenSetup<NeuralActorCritic> setup;
  auto runner = RunGolden<double, int>("cart-pole-swing-up", parameters, setup);
  ASSERT_EQ(setup.episodes.size(), 3u);
  for (int e = 0; e < 3; ++e) {
    EXPECT_EQ(setup.episodes[e].first, expected[e].first) << "episode " << e + 1;
    ExpectRelativelyNear(setup.episodes[e].second, expected[e].second, "return of episode " + std::to_string(e + 1));
  }
  // The weights when the third episode ended: the harness stopped there, before the step of a
  // fourth episode that dotRL's lazy loop takes next (as in the Q-learning trace, §8 #1).
  const WeightStats actor = StatsOf(setup.actor_weights), critic = StatsOf(setup.critic_weights);
  EXPECT_EQ(actor.count, NumberAfter((*golden)[2], "count"));
  EXPECT_EQ(critic.count, NumberAfter((*golden)[3], "count"));
  ExpectRelativelyNear(actor.sum, NumberAfter((*golden)[2], "sum"), "actor weight sum", actor.sum_of_magnitudes);
  ExpectRelativelyNear(actor.sum_of_squares, NumberAfter((*golden)[2], "sumsq"), "actor weight sum of squares");
  ExpectRelativelyNear(critic.sum, NumberAfter((*golden)[3], "sum"), "critic weight sum", critic.sum_of_magnitudes);
  ExpectRelativelyNear(critic.sum_of_squares, NumberAfter((*golden)[3], "sumsq"), "critic weight sum of squares");
  // V and θ of the start state s0 = (0, 0, sin π, cos π, 0) with those weights.
  MultilayerPerceptron critic_then = setup.agent->Critic(), actor_then = setup.agent->Actor();
  critic_then.SetWeights(setup.critic_weights);
  actor_then.SetWeights(setup.actor_weights);
  const double s0[] = {0, 0, std::sin(3.141592653589793), std::cos(3.141592653589793), 0};
  ExpectRelativelyNear(critic_then.Forward(s0)[0], NumberAfter((*golden)[4], "V\\(s_start\\)"), "V(s_start)");
  std::smatch theta;
  ASSERT_TRUE(std::regex_search((*golden)[4], theta, std::regex(R"(actor\(s_start\)=\[([^\]]*)\])")));
  std::stringstream values(theta[1].str());
  std::string value;
  // θ_i sums its hidden inputs (|atan| < π/2) times weights up to ~10 that mostly cancel, so like a
  // weight sum it is compared relative to its terms' magnitude bound π/2·Σ_j|w_ij| + |b_i|. After
  // 225 learning steps with TD errors in the hundreds the rounding differences reach 6e-10 of that
  // scale on this platform, too close to 1e-9 to leave room for another libm: 1e-8 here.
  const Eigen::Index hidden = 20, first_output_weight = hidden * (5 + 1);
  for (int i = 0; std::getline(values, value, ','); ++i) {
    const auto row = setup.actor_weights.segment(first_output_weight + i * (hidden + 1), hidden + 1);
    const double scale = 3.141592653589793 / 2 * row.head(hidden).cwiseAbs().sum() + std::abs(row[hidden]);
    ExpectRelativelyNear(actor_then.Forward(s0)[i], std::stod(value), "theta_" + std::to_string(i) + "(s_start)", scale,
                         1e-8);
  }
  std::cout << "largest relative difference from dotRL so far: " << worst_relative_error << "\n";
}

TEST(ActorCriticGoldenTest, DiscreteActionsOnCartPoleSwingUpReproduceTheWeightsAfterThreeSteps) {
  auto golden = GoldenSection("== same agent, only 3 steps:", 1);
  if (!golden) GTEST_SKIP() << "golden trace not found under " << RLBRIDGE_SHARED_DIR << "/golden; skipping";
  const std::string& line = (*golden)[0];
  const std::string actor_part = line.substr(0, line.find('|')), critic_part = line.substr(line.find('|'));
  auto parameters = kCartPole;
  parameters.insert(parameters.end(), {{"experiment.total_steps", "3"}, {"experiment.episodes", "0"}});
  GoldenSetup<NeuralActorCritic> setup;
  auto runner = RunGolden<double, int>("cart-pole-swing-up", parameters, setup);
  const WeightStats actor = StatsOf(setup.agent->Actor().Weights()), critic = StatsOf(setup.agent->Critic().Weights());
  ExpectRelativelyNear(actor.sum, NumberAfter(actor_part, "sum"), "actor weight sum", actor.sum_of_magnitudes);
  ExpectRelativelyNear(actor.sum_of_squares, NumberAfter(actor_part, "sumsq"), "actor weight sum of squares");
  ExpectRelativelyNear(critic.sum, NumberAfter(critic_part, "sum"), "critic weight sum", critic.sum_of_magnitudes);
  ExpectRelativelyNear(critic.sum_of_squares, NumberAfter(critic_part, "sumsq"), "critic weight sum of squares");
  std::smatch first;
  const std::string weights_line = (*golden)[1];
  ASSERT_TRUE(std::regex_search(weights_line, first, std::regex(R"(actor weights\[0\.\.5\]=\[([^\]]*)\])")));
  std::stringstream values(first[1].str());
  std::string value;
  for (int k = 0; std::getline(values, value, ','); ++k)
    ExpectRelativelyNear(setup.agent->Actor().Weights()[k], std::stod(value), "actor weight " + std::to_string(k));
  std::cout << "largest relative difference from dotRL so far: " << worst_relative_error << "\n";
}

// §8 #28: the trace needs dotRL's penalty gradient (the action's activations, the updated weights);
// taking it before the update instead departs from the trace once an output passes ±max_theta.
TEST(ActorCriticGoldenTest, ConsistentPenaltyGradientDepartsFromTheTrace) {
  auto golden = GoldenSection("== ActorCritic (cont. state, discrete action; defaults) on CartPoleSwingUp", 2);
  if (!golden) GTEST_SKIP() << "golden trace not found under " << RLBRIDGE_SHARED_DIR << "/golden; skipping";
  auto parameters = kCartPole;
  parameters.insert(parameters.end(), {{"experiment.episodes", "3"},
                                       {"experiment.steps_per_episode", "200"},
                                       {"agent.penalty_gradient", "consistent"}});
  GoldenSetup<NeuralActorCritic> setup;
  auto runner = RunGolden<double, int>("cart-pole-swing-up", parameters, setup);
  const double expected = NumberAfter((*golden)[2], "sumsq");
  EXPECT_GT(std::abs(StatsOf(setup.actor_weights).sum_of_squares - expected) / expected, 1e-6);
}

TEST(ActorCriticGoldenTest, ContinuousActionsOnRobotWeightliftingReproduceThreeEpisodes) {
  auto golden = GoldenSection("== ActorCritic (cont/cont; defaults) on RobotWeightlifting", 3);
  if (!golden) GTEST_SKIP() << "golden trace not found under " << RLBRIDGE_SHARED_DIR << "/golden; skipping";
  const auto expected = EpisodesIn((*golden)[1]);
  ASSERT_EQ(expected.size(), 3u);
  GoldenSetup<GaussianActorCritic> setup;
  auto runner = RunGolden<double, double>("robot-weightlifting",
                                          {{"environment.integrator", "dotrl"},
                                           {"environment.max_tau", "1"},
                                           {"experiment.episodes", "3"},
                                           {"experiment.steps_per_episode", "100"}},
                                          setup);
  ASSERT_EQ(setup.episodes.size(), 3u);
  for (int e = 0; e < 3; ++e) {
    EXPECT_EQ(setup.episodes[e].first, expected[e].first) << "episode " << e + 1;
    ExpectRelativelyNear(setup.episodes[e].second, expected[e].second, "return of episode " + std::to_string(e + 1));
  }
  // The weights when the third episode ended: the harness stopped there, before the step of a
  // fourth episode that dotRL's lazy loop takes next (as in the Q-learning trace, §8 #1).
  const WeightStats actor = StatsOf(setup.actor_weights), critic = StatsOf(setup.critic_weights);
  EXPECT_EQ(actor.count, NumberAfter((*golden)[2], "count"));
  EXPECT_EQ(critic.count, NumberAfter((*golden)[3], "count"));
  ExpectRelativelyNear(actor.sum, NumberAfter((*golden)[2], "sum"), "actor weight sum", actor.sum_of_magnitudes);
  ExpectRelativelyNear(actor.sum_of_squares, NumberAfter((*golden)[2], "sumsq"), "actor weight sum of squares");
  ExpectRelativelyNear(critic.sum, NumberAfter((*golden)[3], "sum"), "critic weight sum", critic.sum_of_magnitudes);
  ExpectRelativelyNear(critic.sum_of_squares, NumberAfter((*golden)[3], "sumsq"), "critic weight sum of squares");
  std::cout << "largest relative difference from dotRL so far: " << worst_relative_error << "\n";
}

}  // namespace
}  // namespace rlbridge
