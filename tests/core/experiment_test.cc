#include "core/experiment.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <functional>
#include <thread>

#include "agents/q_learning.h"
#include "tests/core/test_components.h"

namespace rlbridge {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
using testing::CallLog;
using testing::Corridor;
using testing::RightWalker;

class RecordingObserver final : public ExperimentObserver {
 public:
  explicit RecordingObserver(CallLog* log) : log_(log) {}
  void ExperimentStarted() override { log_->push_back("obs.ExperimentStarted"); }
  void EpisodeStarted() override { log_->push_back("obs.EpisodeStarted"); }
  void StepDone() override {
    log_->push_back("obs.StepDone");
    if (on_step) on_step();
  }
  void EpisodeEnded() override {
    log_->push_back("obs.EpisodeEnded");
    if (on_episode_end) on_episode_end();
  }
  void ExperimentEnded() override { log_->push_back("obs.ExperimentEnded"); }
  std::function<void()> on_step;
  std::function<void()> on_episode_end;

 private:
  CallLog* log_;
};

struct Harness {
  CallLog log;
  Experiment<int, int> experiment{std::make_unique<RightWalker>(&log), std::make_unique<Corridor>(&log)};
  RecordingObserver observer{&log};

  RunResult Run(std::stop_token stop = {}) {
    log.clear();
    ExperimentObserver* observers[] = {&observer};
    return experiment.Run(observers, stop);
  }
  long Count(const std::string& call) const { return std::count(log.begin(), log.end(), call); }
  double Value(const char* name) const { return experiment.Source("experiment")->Find(name)->read().value_or(-999); }
};

const std::vector<std::string> kOneStep = {"agent.GetActionWhenLearning", "env.PerformAction", "agent.Learn",
                                           "obs.StepDone"};
const std::vector<std::string> kTerminalStep = {"agent.GetActionWhenLearning", "env.PerformAction",
                                                "agent.Learn(terminal)", "obs.StepDone"};
const std::vector<std::string> kEpisodeStart = {"env.StartEpisode", "agent.EpisodeStarted", "obs.EpisodeStarted"};

std::vector<std::string> Concat(std::initializer_list<std::vector<std::string>> parts) {
  std::vector<std::string> all;
  for (const auto& part : parts) all.insert(all.end(), part.begin(), part.end());
  return all;
}

TEST(ExperimentTest, EagerLoopRunsExactlyNEpisodesInThePapersOrder) {
  Harness h;
  h.experiment.SetParameter("experiment.episodes", "2");
  RunResult result = h.Run();
  EXPECT_EQ(result.outcome, RunResult::Outcome::kCompleted);
  EXPECT_EQ(result.episodes_completed, 2);
  EXPECT_EQ(result.total_steps, 6);
  const std::vector<std::string> episode_end = {"agent.EpisodeEnded", "obs.EpisodeEnded"};
  EXPECT_EQ(h.log, Concat({{"agent.ExperimentStarted", "obs.ExperimentStarted"}, kEpisodeStart, kOneStep, kOneStep,
                           kTerminalStep, episode_end, kEpisodeStart, kOneStep, kOneStep, kTerminalStep, episode_end,
                           {"agent.ExperimentEnded", "env.ExperimentEnded", "obs.ExperimentEnded"}}));
}

TEST(ExperimentTest, LazyLoopReproducesDotRLsExtraStepOfEpisodeNPlusOne) {
  Harness h;
  h.experiment.SetParameter("experiment.episodes", "2");
  h.experiment.SetParameter("experiment.lazy_episode_end", "true");
  RunResult result = h.Run();
  EXPECT_EQ(result.episodes_completed, 2);
  EXPECT_EQ(result.total_steps, 7);  // 3 + 3 + the one step of episode 3 that never ends
  EXPECT_EQ(h.Count("agent.EpisodeEnded"), 2);
  EXPECT_EQ(h.Count("agent.EpisodeStarted"), 3);
  const std::vector<std::string> tail = Concat({kTerminalStep, {"agent.EpisodeEnded", "obs.EpisodeEnded"},
                                                kEpisodeStart, kOneStep,
                                                {"agent.ExperimentEnded", "env.ExperimentEnded", "obs.ExperimentEnded"}});
  EXPECT_EQ(std::vector<std::string>(h.log.end() - tail.size(), h.log.end()), tail);
}

TEST(ExperimentTest, StepLimitEndsTheEpisodeWithoutATerminalFlag) {
  Harness h;
  h.experiment.SetParameter("agent.stride", "0");
  h.experiment.SetParameter("experiment.episodes", "2");
  h.experiment.SetParameter("experiment.steps_per_episode", "4");
  RunResult result = h.Run();
  EXPECT_EQ(result.total_steps, 8);
  EXPECT_EQ(h.Count("agent.EpisodeEnded"), 2);
  EXPECT_EQ(h.Count("agent.Learn(terminal)"), 0);
  EXPECT_EQ(h.Value("episode_length"), 4);
}

TEST(ExperimentTest, TotalStepLimitCutsTheLastEpisodeAndEndsIt) {
  Harness h;
  h.experiment.SetParameter("experiment.total_steps", "5");
  RunResult result = h.Run();
  EXPECT_EQ(result.outcome, RunResult::Outcome::kCompleted);
  EXPECT_EQ(result.total_steps, 5);
  EXPECT_EQ(result.episodes_completed, 2);
  EXPECT_EQ(h.Value("episode_length"), 2);
}

TEST(ExperimentTest, PublishesCountersAndTheLastEpisodesReturn) {
  Harness h;
  h.experiment.SetParameter("experiment.episodes", "2");
  const ReportedValues& values = *h.experiment.Source("experiment");
  EXPECT_FALSE(values.Find("reward")->read().has_value());
  std::vector<std::vector<double>> at_episode_end;
  h.observer.on_episode_end = [&] {
    at_episode_end.push_back({h.Value("episode"), h.Value("step"), h.Value("total_steps"), h.Value("reward"),
                              h.Value("episode_return"), h.Value("episode_length")});
  };
  (void)h.Run();
  EXPECT_THAT(at_episode_end, ElementsAre(std::vector<double>{1, 3, 3, -1, -3, 3}, std::vector<double>{2, 3, 6, -1, -3, 3}));
}

TEST(ExperimentTest, StopTokenEndsTheRunBetweenStepsAndDeliversTheEnd) {
  Harness h;
  std::stop_source stop;
  h.observer.on_step = [&] {
    if (h.Value("total_steps") == 4) stop.request_stop();
  };
  RunResult result = h.Run(stop.get_token());
  EXPECT_EQ(result.outcome, RunResult::Outcome::kStopped);
  EXPECT_EQ(result.total_steps, 4);
  EXPECT_EQ(h.Count("agent.EpisodeEnded"), 1);  // the interrupted second episode did not end
  EXPECT_THAT(std::vector<std::string>(h.log.end() - 3, h.log.end()),
              ElementsAre("agent.ExperimentEnded", "env.ExperimentEnded", "obs.ExperimentEnded"));
}

TEST(ExperimentTest, ComponentFailureEndsTheRunWithWhoWhereAndWhy) {
  CallLog log;
  auto corridor = std::make_unique<Corridor>(&log);
  corridor->FailAtStep(5);
  Experiment<int, int> experiment(std::make_unique<RightWalker>(&log), std::move(corridor));
  RecordingObserver observer(&log);
  ExperimentObserver* observers[] = {&observer};
  RunResult result = experiment.Run(observers);
  EXPECT_EQ(result.outcome, RunResult::Outcome::kFailed);
  EXPECT_EQ(result.error,
            "episode 2, step 2: environment PerformAction failed: link to the robot lost; run ended, ExperimentEnded "
            "delivered");
  EXPECT_EQ(result.total_steps, 4);
  // Both components hear the end after the failure, then the observers: the environment too,
  // though it is the one that failed.
  EXPECT_THAT(std::vector<std::string>(log.end() - 3, log.end()),
              ElementsAre("agent.ExperimentEnded", "env.ExperimentEnded", "obs.ExperimentEnded"));
}

// An agent that logs its end and fails on its first action.
class BrokenAgent final : public Agent<int, int> {
 public:
  explicit BrokenAgent(CallLog* log) : log_(log) {}
  void ExperimentStarted(const EnvironmentDescription<int, int>&) override {}
  void EpisodeStarted(const State<int>&) override {}
  const Action<int>& GetActionWhenLearning(const State<int>&) override {
    throw std::runtime_error("policy table corrupt");
  }
  void Learn(const Sample<int, int>&) override {}
  void EpisodeEnded() override {}
  void ExperimentEnded() override { log_->push_back("agent.ExperimentEnded"); }
  const Action<int>& GetActionWhenNotLearning(const State<int>&) override { return action_; }

 private:
  CallLog* log_;
  Action<int> action_{1};
};

TEST(ExperimentTest, AgentFailureStillDeliversExperimentEndedToTheEnvironment) {
  CallLog log;
  Experiment<int, int> experiment(std::make_unique<BrokenAgent>(&log), std::make_unique<Corridor>(&log));
  const RunResult result = experiment.Run({});
  EXPECT_EQ(result.outcome, RunResult::Outcome::kFailed);
  EXPECT_THAT(result.error, HasSubstr("agent GetActionWhenLearning failed: policy table corrupt"));
  EXPECT_THAT(log, ElementsAre("env.StartEpisode", "agent.ExperimentEnded", "env.ExperimentEnded"));
}

// An agent whose actions have more dimensions than the environment's action space.
class TwoDimensionalWalker final : public Agent<int, int> {
 public:
  void ExperimentStarted(const EnvironmentDescription<int, int>&) override {}
  void EpisodeStarted(const State<int>&) override {}
  const Action<int>& GetActionWhenLearning(const State<int>&) override { return action_; }
  void Learn(const Sample<int, int>&) override {}
  void EpisodeEnded() override {}
  void ExperimentEnded() override {}
  const Action<int>& GetActionWhenNotLearning(const State<int>&) override { return action_; }

 private:
  Action<int> action_{1, 1};
};

TEST(ExperimentTest, ActionOfTheWrongDimensionalityFailsTheRunBeforeTheEnvironmentSeesIt) {
  CallLog log;
  Experiment<int, int> experiment(std::make_unique<TwoDimensionalWalker>(), std::make_unique<Corridor>(&log));
  const RunResult result = experiment.Run({});
  EXPECT_EQ(result.outcome, RunResult::Outcome::kFailed);
  EXPECT_THAT(result.error, HasSubstr("returned an action of 2 dimensions;"));
  EXPECT_THAT(result.error, HasSubstr("action space has 1"));
  EXPECT_EQ(result.total_steps, 0);
  EXPECT_EQ(std::count(log.begin(), log.end(), "env.PerformAction"), 0);
}

TEST(ExperimentTest, ObserverExceptionPropagatesAfterComponentsHearTheEnd) {
  Harness h;
  h.observer.on_step = [] { throw std::runtime_error("disk full"); };
  EXPECT_THROW((void)h.Run(), std::runtime_error);
  EXPECT_EQ(h.Count("agent.ExperimentEnded"), 1);
  EXPECT_EQ(h.log.back(), "obs.ExperimentEnded");
}

TEST(ExperimentTest, ParameterChangeFromAnotherThreadIsAppliedBetweenSteps) {
  Harness h;
  h.experiment.SetParameter("experiment.episodes", "1");
  h.experiment.SetParameter("experiment.steps_per_episode", "5");
  h.observer.on_step = [&] {
    if (h.Value("total_steps") != 2) return;
    std::thread live_view([&] { h.experiment.RequestParameterChange("agent.stride", "0"); });
    live_view.join();
  };
  RunResult result = h.Run();
  // Walked 2 cells, then stood still until the step limit: never reached cell 3.
  EXPECT_EQ(result.total_steps, 5);
  EXPECT_EQ(h.Count("agent.Learn(terminal)"), 0);
  EXPECT_EQ(static_cast<RightWalker&>(h.experiment.GetAgent()).Stride(), 0);
  auto changed = std::find(h.log.begin(), h.log.end(), "agent.ParametersChanged");
  ASSERT_NE(changed, h.log.end());
  EXPECT_EQ(std::count(h.log.begin(), changed, "obs.StepDone"), 2);
  EXPECT_EQ(*(changed + 1), "agent.GetActionWhenLearning");
}

TEST(ExperimentTest, ParameterChangeRequestsAreValidatedWhenMade) {
  Harness h;
  EXPECT_THAT([&] { h.experiment.RequestParameterChange("agent.strde", "0"); },
              ::testing::ThrowsMessage<ParameterError>(HasSubstr("did you mean 'stride'?")));
  EXPECT_THAT([&] { h.experiment.RequestParameterChange("agent.stride", "7"); },
              ::testing::ThrowsMessage<ParameterError>("agent.stride: 7 is outside [0, 1] (cells per step)"));
  std::string during_run;
  h.observer.on_step = [&] {
    try {
      h.experiment.RequestParameterChange("environment.length", "5");
    } catch (const ParameterError& error) {
      during_run = error.what();
    }
    h.observer.on_step = nullptr;
  };
  (void)h.Run();
  EXPECT_EQ(during_run, "environment.length can only be set before the experiment starts (cells to walk)");
}

TEST(ExperimentTest, ListsEveryParameterWithItsFullPath) {
  Harness h;
  std::vector<std::string> paths;
  for (const auto& info : h.experiment.Parameters()) paths.push_back(info.path);
  EXPECT_THAT(paths, ElementsAre("experiment.episodes", "experiment.steps_per_episode", "experiment.total_steps",
                                 "experiment.presentation_steps", "experiment.lazy_episode_end", "agent.stride",
                                 "environment.length"));
}

// One line per step: (state, action, reward) of the learning run, and each episode's length.
struct Trace {
  std::vector<double> steps;
  std::vector<double> q_table;
  friend bool operator==(const Trace&, const Trace&) = default;
};

Trace RunGrid(std::string_view agent, std::uint64_t seed, int presentation_steps) {
  auto runner = MakeExperiment(agent, "grid",
                               {.seed = seed,
                                .parameters = {{"experiment.episodes", "20"},
                                               {"experiment.presentation_steps", std::to_string(presentation_steps)}}});
  auto& experiment = dynamic_cast<Experiment<int, int>&>(*runner);
  struct StepRecorder final : ExperimentObserver {
    Experiment<int, int>* experiment;
    Trace* trace;
    void StepDone() override {
      const auto& sample = experiment->LastSample();
      trace->steps.insert(trace->steps.end(), {double(sample.previous_state.SingleValue()),
                                               double(sample.action.SingleValue()), sample.reward});
    }
  };
  Trace trace;
  StepRecorder recorder;
  recorder.experiment = &experiment;
  recorder.trace = &trace;
  ExperimentObserver* observers[] = {&recorder};
  EXPECT_EQ(experiment.Run(observers).outcome, RunResult::Outcome::kCompleted);
  if (auto* q = dynamic_cast<QLearning*>(&experiment.GetAgent()))
    for (int s = 0; s < 88; ++s)
      for (int a = 0; a < 4; ++a) trace.q_table.push_back(q->Q(s, a));
  EXPECT_EQ(experiment.PresentationEnvironment() != nullptr, presentation_steps > 0);
  return trace;
}

TEST(ExperimentTest, SameSeedReproducesTheRunBitForBit) {
  Trace first = RunGrid("q-learning", 11, 0);
  EXPECT_EQ(first, RunGrid("q-learning", 11, 0));
  EXPECT_NE(first, RunGrid("q-learning", 12, 0));
}

// The presented task is the learning task: a parameter changed after the presentation copy exists
// reaches the copy too.
TEST(ExperimentTest, APresentationEnvironmentFollowsTheLearningEnvironmentsParameterChanges) {
  auto runner = MakeExperiment("q-learning", "grid", {.seed = 3, .parameters = {{"experiment.presentation_steps", "1"}}});
  auto& experiment = dynamic_cast<Experiment<int, int>&>(*runner);
  experiment.StartPresentationEpisode();
  ASSERT_NE(experiment.PresentationEnvironment(), nullptr);
  experiment.SetParameter("environment.discount", "0.5");
  EXPECT_DOUBLE_EQ(experiment.GetEnvironment().Description().discount, 0.5);
  EXPECT_DOUBLE_EQ(experiment.PresentationEnvironment()->Description().discount, 0.5)
      << "the presented grid kept its old discount";
}

TEST(ExperimentTest, PolicyPresentationLeavesTheLearningRunBitIdentical) {
  EXPECT_EQ(RunGrid("q-learning", 5, 0), RunGrid("q-learning", 5, 3));
  // The random agent draws in its not-learning policy too, so this checks the stream swap.
  EXPECT_EQ(RunGrid("random", 5, 0), RunGrid("random", 5, 2));
}

}  // namespace
}  // namespace rlbridge
