// SARSA (agents/sarsa.h): the update rule, on-policy bootstrapping, the two fixed dotRL quirks
// (COMPONENTS.md §8 #29, #30), learning on Grid, dotRL's golden trace, and allocation-free steps.
// The last needs a counting global operator new, which is defined in this binary only.
#include "agents/sarsa.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <deque>
#include <filesystem>
#include <fstream>
#include <memory>
#include <new>
#include <optional>
#include <regex>
#include <string>
#include <utility>
#include <vector>

#include "core/experiment.h"
#include "core/registry.h"
#include "environments/grid.h"
#include "tests/core/scripted_rng.h"
#include "tests/support/counting_allocator.h"
#include "tests/support/shared_data.h"


namespace rlbridge {
namespace {

// Hands out exactly the draws a test scripted; one more is a test failure, so each test also proves
// when the agent does not draw.
class ScriptedRng final : public Rng {
 public:
  void Script(std::initializer_list<double> draws) { draws_.insert(draws_.end(), draws); }
  double NextDouble() override {
    if (draws_.empty()) {
      ADD_FAILURE() << "the agent drew a random number the test did not script";
      return 0.5;
    }
    const double u = draws_.front();
    draws_.pop_front();
    return u;
  }
  std::size_t Left() const { return draws_.size(); }

 private:
  std::deque<double> draws_;
};

// Defaults: beta = 0.1, epsilon = 0.1. With draws U = 0.5 (no exploration) the action is greedy; with
// U = 0.05 then 0.75 it explores and Next(2) = floor(0.75 * 2) = 1.
constexpr double kGreedy = 0.5, kExplore = 0.05, kPickAction1 = 0.75;

// Two states, two actions, γ = 0.5, and Q(1,0) = 1, Q(1,1) = -1 set by terminal updates (which draw
// nothing): δ = ±10, Q += 0.1 δ.
struct TwoStates {
  Sarsa agent;
  ScriptedRng rng;
  TwoStates() {
    EnvironmentDescription<int, int> description;
    description.state.dimensions = {{.min = 0, .max = 1}};
    description.action.dimensions = {{.min = 0, .max = 1}};
    description.discount = 0.5;
    agent.BindRng(rng);
    agent.ExperimentStarted(description);
    agent.Learn(Terminal(1, 0, 10));
    agent.Learn(Terminal(1, 1, -10));
  }
  static Sample<int, int> Terminal(int s, int a, double r) {
    Sample<int, int> sample{State<int>{s}, Action<int>{a}, State<int>{0}, r};
    sample.current_state.SetTerminal(true);
    return sample;
  }
  static Sample<int, int> Transition(int s, int a, int next, double r) {
    return {State<int>{s}, Action<int>{a}, State<int>{next}, r};
  }
  double Td() const { return *agent.Reported().Find("td")->read(); }
};

TEST(SarsaTest, IsRegisteredAsSarsaWithQLearningsParametersAndTd) {
  auto agent = Registry::Instance().MakeAgent<int, int>("sarsa");
  ASSERT_NE(dynamic_cast<Sarsa*>(agent.get()), nullptr);
  EXPECT_THAT(agent->Parameters().Paths(), ::testing::ElementsAre("beta", "action_selection", "epsilon", "temperature",
                                                                  "carry_action_across_episodes"));
  EXPECT_EQ(agent->Parameters().Find("carry_action_across_episodes")->ValueText(), "false");
  EXPECT_NE(agent->Reported().Find("td"), nullptr);
}

TEST(SarsaTest, UpdateFollowsTheRuleOnAHandComputedTransition) {
  TwoStates t;
  EXPECT_DOUBLE_EQ(t.agent.Q(1, 0), 1);
  EXPECT_DOUBLE_EQ(t.agent.Q(1, 1), -1);
  t.rng.Script({kGreedy});  // a' = argmax Q(1, .) = 0
  t.agent.Learn(TwoStates::Transition(0, 1, 1, -2));
  // δ = r + γ Q(1,0) - Q(0,1) = -2 + 0.5 * 1 - 0 = -1.5
  EXPECT_DOUBLE_EQ(t.Td(), -1.5);
  EXPECT_DOUBLE_EQ(t.agent.Q(0, 1), 0.1 * -1.5);
  EXPECT_EQ(t.rng.Left(), 0u);
}

// Q-learning would bootstrap from max Q(1, .) = 1; SARSA uses the explored a' = 1 and then takes it.
TEST(SarsaTest, BootstrapsFromTheActionItTakesNext) {
  TwoStates t;
  t.rng.Script({kExplore, kPickAction1});
  t.agent.Learn(TwoStates::Transition(0, 1, 1, -2));
  // δ = -2 + 0.5 * Q(1,1) - 0 = -2 + 0.5 * -1 = -2.5
  EXPECT_DOUBLE_EQ(t.Td(), -2.5);
  EXPECT_DOUBLE_EQ(t.agent.Q(0, 1), 0.1 * -2.5);
  EXPECT_EQ(t.agent.GetActionWhenLearning(State<int>{1}).SingleValue(), 1);  // no draw: it was chosen in Learn
  EXPECT_EQ(t.rng.Left(), 0u);
}

TEST(SarsaTest, TerminalStepHasNoBootstrapAndTheNextActionIsDrawnAfresh) {
  TwoStates t;
  t.rng.Script({kExplore, kPickAction1});
  t.agent.Learn(TwoStates::Transition(0, 1, 1, -2));
  t.agent.Learn(TwoStates::Terminal(1, 1, 0));  // δ = 0 + 0 - (-1) = 1
  EXPECT_DOUBLE_EQ(t.Td(), 1);
  EXPECT_DOUBLE_EQ(t.agent.Q(1, 1), -1 + 0.1 * 1);
  t.agent.EpisodeStarted(State<int>{1});
  t.rng.Script({kGreedy});
  EXPECT_EQ(t.agent.GetActionWhenLearning(State<int>{1}).SingleValue(), 0);
  EXPECT_EQ(t.rng.Left(), 0u);
}

// §8 #29: a step limit cut the episode after Learn had picked a' = 1 for state 1; the new episode
// starts in state 0, where the greedy action is 0.
TEST(SarsaTest, EpisodeStartDropsTheActionPickedForTheLastStateOfACutEpisode) {
  TwoStates t;
  t.rng.Script({kExplore, kPickAction1});
  t.agent.Learn(TwoStates::Transition(0, 1, 1, -2));
  t.agent.EpisodeEnded();
  t.agent.EpisodeStarted(State<int>{0});
  t.rng.Script({kGreedy});
  EXPECT_EQ(t.agent.GetActionWhenLearning(State<int>{0}).SingleValue(), 0);
  EXPECT_EQ(t.rng.Left(), 0u);
}

TEST(SarsaTest, CompatibilitySwitchCarriesThePickedActionIntoTheNextEpisodeAsDotRLDid) {
  TwoStates t;
  t.agent.Parameters().Resolve("carry_action_across_episodes", "sarsa").SetText("true");
  t.rng.Script({kExplore, kPickAction1});
  t.agent.Learn(TwoStates::Transition(0, 1, 1, -2));
  t.agent.EpisodeEnded();
  t.agent.EpisodeStarted(State<int>{0});
  EXPECT_EQ(t.agent.GetActionWhenLearning(State<int>{0}).SingleValue(), 1);  // no draw
  EXPECT_EQ(t.rng.Left(), 0u);
}

// §8 #30: the greedy presentation answer (0 in state 1) must not replace the pending a' = 1.
TEST(SarsaTest, PresentationPolicyLeavesThePendingLearningActionAlone) {
  TwoStates t;
  t.rng.Script({kExplore, kPickAction1});
  t.agent.Learn(TwoStates::Transition(0, 1, 1, -2));
  const Action<int>& shown = t.agent.GetActionWhenNotLearning(State<int>{1});
  EXPECT_EQ(shown.SingleValue(), 0);
  EXPECT_EQ(t.agent.GetActionWhenLearning(State<int>{1}).SingleValue(), 1);
  EXPECT_EQ(shown.SingleValue(), 0);  // and the learning answer did not overwrite the shown one
  EXPECT_EQ(t.rng.Left(), 0u);
}

struct Trace {
  std::vector<double> steps;  // (state, action, reward) per learning step
  std::vector<double> q_table;
  friend bool operator==(const Trace&, const Trace&) = default;
};

Trace RunGrid(std::uint64_t seed, int presentation_steps) {
  auto runner = MakeExperiment("sarsa", "grid",
                               {.seed = seed,
                                .parameters = {{"experiment.episodes", "20"},
                                               {"experiment.presentation_steps", std::to_string(presentation_steps)}}});
  auto& experiment = dynamic_cast<Experiment<int, int>&>(*runner);
  struct StepRecorder final : ExperimentObserver {
    Experiment<int, int>* experiment = nullptr;
    Trace trace;
    void StepDone() override {
      const auto& sample = experiment->LastSample();
      trace.steps.insert(trace.steps.end(), {double(sample.previous_state.SingleValue()),
                                             double(sample.action.SingleValue()), sample.reward});
    }
  } recorder;
  recorder.experiment = &experiment;
  ExperimentObserver* observers[] = {&recorder};
  EXPECT_EQ(experiment.Run(observers).outcome, RunResult::Outcome::kCompleted);
  EXPECT_EQ(experiment.PresentationEnvironment() != nullptr, presentation_steps > 0);
  const auto& grid = dynamic_cast<const Grid&>(experiment.GetEnvironment());
  const auto& agent = dynamic_cast<const Sarsa&>(experiment.GetAgent());
  for (int s = 0; s < grid.Width() * grid.Height(); ++s)
    for (int a = 0; a < Grid::kActionCount; ++a) recorder.trace.q_table.push_back(agent.Q(s, a));
  return recorder.trace;
}

// Presentation steps run right after Learn picked the pending action, where dotRL's shared action
// object would have been overwritten.
TEST(SarsaTest, PolicyPresentationLeavesTheLearningRunBitIdentical) {
  const Trace alone = RunGrid(5, 0);
  EXPECT_EQ(alone, RunGrid(5, 3));
  EXPECT_NE(alone, RunGrid(6, 0));  // the trace does depend on the run
}

TEST(SarsaTest, LearnsTheOptimalReturnOnCichoszPhd) {
  auto runner = MakeExperiment(
      "sarsa", "grid", {.seed = 1, .parameters = {{"environment.grid_type", "cichosz-phd"}, {"experiment.episodes", "3000"}}});
  auto& experiment = dynamic_cast<Experiment<int, int>&>(*runner);
  ASSERT_EQ(experiment.Run().outcome, RunResult::Outcome::kCompleted);
  Grid grid;
  grid.Parameters().Resolve("grid_type", "grid").SetText("cichosz-phd");
  grid.ParametersChanged();
  grid.StartEpisode();
  double greedy_return = 0;
  for (int t = 0; t < 1000 && !grid.CurrentState().IsTerminal(); ++t)
    greedy_return += grid.PerformAction(experiment.GetAgent().GetActionWhenNotLearning(grid.CurrentState()));
  EXPECT_EQ(greedy_return, -19);  // 20 moves, COMPONENTS.md §4.7
}

// The golden trace: "SARSA (defaults) on Grid Simple, SeqRandom in env and agent, 30 episodes, step
// limit 500" (COMPONENTS.md §7.4), made with dotRL's lazy loop and its start draw.
struct Golden {
  std::vector<std::pair<int, int>> episodes;  // (steps, return)
  double sum_of_q = 0;
};

const std::filesystem::path kGoldenFile = testing::SharedPath("golden/golden_traces.txt");

// The SARSA section of the golden file, or nullopt when the section is missing or no longer
// parses (the file being there, that is a failure, not a skip).
std::optional<Golden> ReadGolden() {
  std::ifstream file(kGoldenFile);
  if (!file) return std::nullopt;
  std::string line;
  while (std::getline(file, line) && line.rfind("== SARSA (defaults) on Grid Simple", 0) != 0) {
  }
  if (!file) return std::nullopt;
  Golden golden;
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
  double sum_of_q = 0;
  double last_td = 0;
  std::int64_t total_steps = 0;
};

// SARSA defaults on Grid Simple with dotRL's start draw and the scripted streams.
GoldenRun RunGoldenSetup(bool carry_action, bool lazy_episode_end) {
  auto runner = MakeExperiment("sarsa", "grid",
                               {.parameters = {{"experiment.episodes", "30"},
                                               {"experiment.steps_per_episode", "500"},
                                               {"experiment.lazy_episode_end", lazy_episode_end ? "true" : "false"},
                                               {"environment.start_draw", "dotrl"},
                                               {"agent.carry_action_across_episodes", carry_action ? "true" : "false"}},
                                .rng_factory = testing::GoldenRatioRngFactory()});
  auto& experiment = dynamic_cast<Experiment<int, int>&>(*runner);
  struct EpisodeRecorder final : ExperimentObserver {
    const ReportedValues* values = nullptr;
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
  auto& agent = dynamic_cast<Sarsa&>(experiment.GetAgent());
  return {recorder.episodes, agent.SumOfQ(), *agent.Reported().Find("td")->read(), result.total_steps};
}

// As for Q-learning, the trace's Σ Q is the table after exactly 30 episodes, which the eager loop
// computes. dotRL carried actions across its five step-limited episodes, so the trace needs the
// compatibility switch.
TEST(SarsaTest, ReproducesDotRLsGoldenTraceOnGridSimpleWithTheCarrySwitch) {
  RLBRIDGE_SKIP_WITHOUT_SHARED(kGoldenFile);
  auto golden = ReadGolden();
  ASSERT_TRUE(golden) << "the 'SARSA (defaults) on Grid Simple' section of " << kGoldenFile
                      << " is missing or no longer parses";
  ASSERT_EQ(golden->episodes.size(), 30u);
  GoldenRun eager = RunGoldenSetup(true, false);
  EXPECT_EQ(eager.episodes, golden->episodes);
  EXPECT_DOUBLE_EQ(eager.sum_of_q, golden->sum_of_q);
  EXPECT_EQ(eager.last_td, 0);  // the trace's td(last)=0
}

// The lazy loop gives the same 30 episodes plus one step of episode 31, whose update is the only
// difference in the table.
TEST(SarsaTest, LazyLoopAddsOneUpdateFromTheExtraStep) {
  RLBRIDGE_SKIP_WITHOUT_SHARED(kGoldenFile);
  auto golden = ReadGolden();
  ASSERT_TRUE(golden) << "the 'SARSA (defaults) on Grid Simple' section of " << kGoldenFile
                      << " is missing or no longer parses";
  GoldenRun eager = RunGoldenSetup(true, false);
  GoldenRun lazy = RunGoldenSetup(true, true);
  EXPECT_EQ(lazy.episodes, golden->episodes);
  EXPECT_EQ(lazy.total_steps, eager.total_steps + 1);
  EXPECT_NEAR(lazy.sum_of_q, golden->sum_of_q + 0.1 * lazy.last_td, 1e-12);
}

// Why the switch exists: with the fix, the first episode after the first step-limited one (the
// third, 500 steps) already differs from dotRL's.
TEST(SarsaTest, FixedEpisodeStartDivergesFromTheGoldenTraceAfterTheFirstCutEpisode) {
  RLBRIDGE_SKIP_WITHOUT_SHARED(kGoldenFile);
  auto golden = ReadGolden();
  ASSERT_TRUE(golden) << "the 'SARSA (defaults) on Grid Simple' section of " << kGoldenFile
                      << " is missing or no longer parses";
  GoldenRun fixed = RunGoldenSetup(false, false);
  ASSERT_EQ(fixed.episodes.size(), 30u);
  EXPECT_EQ(std::vector(fixed.episodes.begin(), fixed.episodes.begin() + 3),
            std::vector(golden->episodes.begin(), golden->episodes.begin() + 3));
  EXPECT_NE(fixed.episodes[3], golden->episodes[3]);
}

// Allocations between warm-up step 1000 and step 11000 of Grid + SARSA (episode boundaries
// included), as tests/core/allocation_test.cc counts them for Q-learning.
long AllocationsInWarmSteps(const char* presentation_steps) {
  auto runner = MakeExperiment("sarsa", "grid",
                               {.seed = 9,
                                .parameters = {{"experiment.episodes", "0"},
                                               {"experiment.total_steps", "12000"},
                                               {"experiment.presentation_steps", presentation_steps}}});
  struct Window final : ExperimentObserver {
    const ReportedValue* total_steps = nullptr;
    testing::CountingWindow counting;
    void StepDone() override {
      const auto step = static_cast<long>(*total_steps->read());
      if (step == 1000) counting.Open();
      if (step == 11000) counting.Close();
    }
  } window;
  window.total_steps = runner->Source("experiment")->Find("total_steps");
  ExperimentObserver* observers[] = {&window};
  RunResult result = runner->Run(observers);
  EXPECT_EQ(result.total_steps, 12000);
  return window.counting.Count();
}

TEST(SarsaTest, WarmStepsAllocateNothing) {
  EXPECT_EQ(AllocationsInWarmSteps("0"), 0);
  EXPECT_EQ(AllocationsInWarmSteps("2"), 0);
}

// Kept alive in a global so the compiler cannot elide the allocations being counted.
std::unique_ptr<std::vector<int>> escaped;

TEST(SarsaTest, TheAllocationCounterSeesAllocations) {
  long count = 0;
  {
    testing::CountAllocations counting;
    escaped = std::make_unique<std::vector<int>>(100);
    count = counting.Count();
  }
  EXPECT_EQ(count, 2);  // the vector object and its storage
  escaped.reset();
}

}  // namespace
}  // namespace rlbridge
