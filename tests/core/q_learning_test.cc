#include "agents/q_learning.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <queue>
#include <regex>
#include <sstream>

#include "core/experiment.h"
#include "environments/grid.h"
#include "tests/core/scripted_rng.h"
#include "tests/support/shared_data.h"

namespace rlbridge {
namespace {

struct Trained {
  std::unique_ptr<ExperimentRunner> runner;
  Experiment<int, int>& experiment() { return dynamic_cast<Experiment<int, int>&>(*runner); }
  QLearning& agent() { return dynamic_cast<QLearning&>(experiment().GetAgent()); }
};

Trained Train(const std::string& map, int episodes, std::uint64_t seed) {
  Trained trained{MakeExperiment("q-learning", "grid",
                                 {.seed = seed,
                                  .parameters = {{"environment.grid_type", map},
                                                 {"experiment.episodes", std::to_string(episodes)}}})};
  EXPECT_EQ(trained.experiment().Run().outcome, RunResult::Outcome::kCompleted);
  return trained;
}

// The return of the agent's greedy policy from the grid's current position (capped at 1000 steps).
double GreedyReturn(QLearning& agent, Grid& grid) {
  double total = 0;
  for (int t = 0; t < 1000 && !grid.CurrentState().IsTerminal(); ++t)
    total += grid.PerformAction(agent.GetActionWhenNotLearning(grid.CurrentState()));
  return total;
}

// Shortest number of moves from every free cell to the goal, by breadth-first search.
std::vector<int> DistancesToGoal(const Grid& grid) {
  const int w = grid.Width(), h = grid.Height();
  std::vector<int> distance(w * h, -1);
  std::queue<int> frontier;
  for (int c = 0; c < w * h; ++c)
    if (grid.CellAt(c % w, c / w) == Grid::kGoal) distance[c] = 0, frontier.push(c);
  while (!frontier.empty()) {
    const int c = frontier.front();
    frontier.pop();
    const int moves[4][2] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
    for (const auto& m : moves) {
      const int x = c % w + m[0], y = c / w + m[1];
      if (x < 0 || y < 0 || x >= w || y >= h || grid.CellAt(x, y) == Grid::kWall || distance[y * w + x] >= 0) continue;
      distance[y * w + x] = distance[c] + 1;
      frontier.push(y * w + x);
    }
  }
  return distance;
}

TEST(QLearningTest, LearnsTheOptimalReturnOnCichoszPhd) {
  Trained trained = Train("cichosz-phd", 3000, 1);
  Grid grid;
  grid.Parameters().Resolve("grid_type", "grid").SetText("cichosz-phd");
  grid.ParametersChanged();
  grid.StartEpisode();
  EXPECT_EQ(GreedyReturn(trained.agent(), grid), -19);  // 20 moves, COMPONENTS.md §4.7
}

TEST(QLearningTest, LearnsShortestPathsFromEveryStartOfTheSimpleMap) {
  Trained trained = Train("simple", 10000, 3);
  Grid grid;
  const std::vector<int> distance = DistancesToGoal(grid);
  for (int c = 0; c < grid.Width() * grid.Height(); ++c) {
    if (grid.CellAt(c % grid.Width(), c / grid.Width()) != Grid::kFree) continue;
    grid.PlaceAt(c % grid.Width(), c / grid.Width());
    EXPECT_EQ(GreedyReturn(trained.agent(), grid), -(distance[c] - 1)) << "from cell " << c;
  }
}

TEST(QLearningTest, TemporalDifferenceFollowsTheUpdateRule) {
  QLearning agent;
  EnvironmentDescription<int, int> description;
  description.state.dimensions = {{.min = 0, .max = 1}};
  description.action.dimensions = {{.min = 0, .max = 1}};
  description.discount = 0.5;
  agent.ExperimentStarted(description);
  Sample<int, int> sample{State<int>{0}, Action<int>{1}, State<int>{1}, -2.0};
  agent.Learn(sample);  // δ = -2 + 0.5 * 0 - 0
  EXPECT_DOUBLE_EQ(agent.Q(0, 1), 0.1 * -2);
  EXPECT_DOUBLE_EQ(*agent.Reported().Find("td")->read(), -2);
  Sample<int, int> into_state_0{State<int>{1}, Action<int>{0}, State<int>{0}, 1.0};
  agent.Learn(into_state_0);  // max_a Q(0, a) = max(0, -0.2) = 0
  EXPECT_DOUBLE_EQ(agent.Q(1, 0), 0.1);
  sample.current_state.SetTerminal(true);
  sample.previous_state = State<int>{1};
  sample.action = Action<int>{0};
  sample.reward = 0;
  agent.Learn(sample);  // terminal: no bootstrap; δ = 0 - 0.1
  EXPECT_DOUBLE_EQ(agent.Q(1, 0), 0.1 + 0.1 * -0.1);
}

TEST(QLearningTest, BoltzmannFavoursTheBetterActionAndSurvivesLargeNegativeValues) {
  QLearning agent;
  agent.Parameters().Resolve("action_selection", "q").SetText("boltzmann");
  agent.Parameters().Resolve("temperature", "q").SetText("0.5");
  agent.Parameters().Resolve("beta", "q").SetText("1");
  EnvironmentDescription<int, int> description;
  description.state.dimensions = {{.min = 0, .max = 0}};
  description.action.dimensions = {{.min = 0, .max = 1}};
  description.discount = 0;
  agent.ExperimentStarted(description);
  // Q(0,0) = -1000, Q(0,1) = -1001: exp(Q/T) would underflow to 0 for both.
  agent.Learn({State<int>{0}, Action<int>{0}, State<int>{0}, -1000.0});
  agent.Learn({State<int>{0}, Action<int>{1}, State<int>{0}, -1001.0});
  SeededRng rng(2, "agent");
  agent.BindRng(rng);
  int first = 0;
  for (int i = 0; i < 10000; ++i) first += agent.GetActionWhenLearning(State<int>{0}).SingleValue() == 0;
  // p(0) = 1 / (1 + e^-2) = 0.881
  EXPECT_NEAR(first / 10000.0, 0.881, 0.02);
}

// The golden trace: "QLearning (defaults) on Grid Simple, SeqRandom in env and agent, 30 episodes,
// step limit 500", made with dotRL's lazy loop and its start draw.
struct GoldenQLearning {
  std::vector<std::pair<int, int>> episodes;  // (steps, return)
  double sum_of_q = 0;
};

const std::filesystem::path kGoldenFile = testing::SharedPath("golden/golden_traces.txt");

// The Q-learning section of the golden file, or nullopt when the section is missing or no longer
// parses (the file being there, that is a failure, not a skip).
std::optional<GoldenQLearning> ReadGolden() {
  std::ifstream file(kGoldenFile);
  if (!file) return std::nullopt;
  std::string line;
  while (std::getline(file, line) && line.rfind("== QLearning (defaults) on Grid Simple", 0) != 0) {
  }
  if (!file) return std::nullopt;
  GoldenQLearning golden;
  std::getline(file, line);
  static const std::regex pair(R"(\((\d+),(-?\d+)\))");
  for (auto it = std::sregex_iterator(line.begin(), line.end(), pair); it != std::sregex_iterator(); ++it)
    golden.episodes.emplace_back(std::stoi((*it)[1]), std::stoi((*it)[2]));
  if (golden.episodes.empty()) return std::nullopt;
  std::getline(file, line);
  std::smatch sum;
  if (!std::regex_search(line, sum, std::regex(R"(sum\(Q\)=(\S+))"))) return std::nullopt;
  golden.sum_of_q = std::stod(sum[1]);
  return golden;
}

struct GoldenRun {
  std::vector<std::pair<int, int>> episodes;
  double sum_of_q;
  double last_td;
  std::int64_t total_steps;
};

// Q-learning defaults on Grid Simple with dotRL's start draw and the scripted streams.
GoldenRun RunGoldenSetup(bool lazy_episode_end) {
  auto runner = MakeExperiment("q-learning", "grid",
                               {.parameters = {{"experiment.episodes", "30"},
                                               {"experiment.steps_per_episode", "500"},
                                               {"experiment.lazy_episode_end", lazy_episode_end ? "true" : "false"},
                                               {"environment.start_draw", "dotrl"}},
                                .rng_factory = testing::GoldenRatioRngFactory()});
  auto& experiment = dynamic_cast<Experiment<int, int>&>(*runner);
  struct EpisodeRecorder final : ExperimentObserver {
    const ReportedValues* values;
    std::vector<std::pair<int, int>> episodes;
    void EpisodeEnded() override {
      episodes.emplace_back(static_cast<int>(*values->Find("episode_length")->read()),
                            static_cast<int>(*values->Find("episode_return")->read()));
    }
  } recorder;
  recorder.values = experiment.Source("experiment");
  ExperimentObserver* observers[] = {&recorder};
  RunResult result = experiment.Run(observers);
  EXPECT_EQ(result.outcome, RunResult::Outcome::kCompleted);
  auto& agent = dynamic_cast<QLearning&>(experiment.GetAgent());
  return {recorder.episodes, agent.SumOfQ(), *agent.Reported().Find("td")->read(), result.total_steps};
}

// The trace's 30 (steps, return) pairs come out of both loops; its Σ Q is the table after exactly
// those 30 episodes, i.e. without the extra step dotRL's lazy loop takes (the harness stopped
// before it), which is what the eager loop computes.
TEST(QLearningTest, ReproducesDotRLsGoldenTraceOnGridSimple) {
  RLBRIDGE_SKIP_WITHOUT_SHARED(kGoldenFile);
  auto golden = ReadGolden();
  ASSERT_TRUE(golden) << "the 'QLearning (defaults) on Grid Simple' section of " << kGoldenFile
                      << " is missing or no longer parses";
  ASSERT_EQ(golden->episodes.size(), 30u);
  GoldenRun eager = RunGoldenSetup(false);
  EXPECT_EQ(eager.episodes, golden->episodes);
  EXPECT_DOUBLE_EQ(eager.sum_of_q, golden->sum_of_q);
  EXPECT_EQ(eager.last_td, 0);  // the trace's td(last)=0
}

// dotRL's lazy loop gives the same 30 episodes, then one step of episode 31 whose update is the
// only difference in the table: Σ Q moves by exactly beta * td of that step.
TEST(QLearningTest, LazyLoopAddsOneUpdateFromTheExtraStep) {
  RLBRIDGE_SKIP_WITHOUT_SHARED(kGoldenFile);
  auto golden = ReadGolden();
  ASSERT_TRUE(golden) << "the 'QLearning (defaults) on Grid Simple' section of " << kGoldenFile
                      << " is missing or no longer parses";
  GoldenRun eager = RunGoldenSetup(false);
  GoldenRun lazy = RunGoldenSetup(true);
  EXPECT_EQ(lazy.episodes, golden->episodes);
  EXPECT_EQ(lazy.total_steps, eager.total_steps + 1);
  EXPECT_NE(lazy.last_td, 0);
  EXPECT_NEAR(lazy.sum_of_q, golden->sum_of_q + 0.1 * lazy.last_td, 1e-12);
}

}  // namespace
}  // namespace rlbridge
