// RLGlueAgent against a scripted remote agent on loopback: the conversation a run causes, for every
// problem type, and the errors a misbehaving or vanished remote ends the run with.
#include "proxies/rlglue_agent.h"

#include <array>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "codec/taskspec/taskspec.h"
#include "core/experiment.h"
#include "core/registry.h"
#include "core/reporting/csv_report.h"
#include "core/reporting/report_spec.h"
#include "core/rng.h"
#include "tests/proxies/proxy_test_components.h"
#include "tests/proxies/remote_scripts.h"
#include "tests/proxies/scripted_remote.h"

namespace rlbridge::proxies {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
using testing::AgentScriptOptions;
using testing::ControlAnswers;
using testing::Corridor;
using testing::ScriptedAgent;
using testing::ServeAsAgent;

// A proxy on an ephemeral port, already listening, so the scripted remote can connect before the
// run starts accepting.
template <class S, class A>
std::unique_ptr<RLGlueAgent<S, A>> ListeningProxy(std::uint16_t& port) {
  auto proxy = std::make_unique<RLGlueAgent<S, A>>();
  proxy->Parameters().Find("port")->SetText("0");
  proxy->Parameters().Find("accept_timeout")->SetText("30");
  port = proxy->Listen();
  return proxy;
}

template <class S, class A>
std::unique_ptr<Experiment<S, A>> CorridorExperiment(std::unique_ptr<RLGlueAgent<S, A>> proxy, int length,
                                                     std::vector<std::pair<std::string, std::string>> parameters) {
  return std::make_unique<Experiment<S, A>>(std::move(proxy), std::make_unique<Corridor<S, A>>(length),
                                            ExperimentConfig{.seed = 7, .parameters = std::move(parameters)});
}

template <class Pair>
class RLGlueAgentTypedTest : public ::testing::Test {};
template <class S, class A>
struct Types {
  using State = S;
  using Action = A;
};
using ProblemTypes = ::testing::Types<Types<int, int>, Types<double, int>, Types<double, double>>;
TYPED_TEST_SUITE(RLGlueAgentTypedTest, ProblemTypes);

TYPED_TEST(RLGlueAgentTypedTest, DrivesTheRemoteThroughWholeEpisodesWithItsOwnDataTypes) {
  using S = typename TypeParam::State;
  using A = typename TypeParam::Action;
  std::uint16_t port = 0;
  auto experiment = CorridorExperiment<S, A>(ListeningProxy<S, A>(port), 3, {{"experiment.episodes", "2"}});
  std::vector<std::string> lines;
  std::string task_spec;
  ScriptedAgent remote(port, wire::Role::kAgent, [&](ScriptedAgent& r) { ServeAsAgent<A>(r, lines, task_spec); });

  const RunResult result = experiment->Run();
  remote.Join();

  ASSERT_EQ(result.outcome, RunResult::Outcome::kCompleted) << result.error;
  EXPECT_EQ(remote.failure(), "");
  // A stock remote (the default) gets no control message: only what RL-Glue itself sends.
  EXPECT_THAT(lines, ElementsAre("init",                                                             //
                                 "start 0", "step -1 1", "step -1 2", "end -1",                    //
                                 "start 0", "step -1 1", "step -1 2", "end -1", "cleanup", "term"));
  // The task spec carries the description in the remote's own types.
  const auto parsed = taskspec::Parse(task_spec);
  ASSERT_TRUE(std::holds_alternative<taskspec::TaskSpec>(parsed)) << task_spec;
  const auto& spec = std::get<taskspec::TaskSpec>(parsed);
  constexpr std::size_t kIntStates = std::is_same_v<S, int>, kIntActions = std::is_same_v<A, int>;
  EXPECT_EQ(spec.NumIntObservations(), kIntStates) << task_spec;
  EXPECT_EQ(spec.NumDoubleObservations(), 1 - kIntStates) << task_spec;
  EXPECT_EQ(spec.NumIntActions(), kIntActions) << task_spec;
  EXPECT_EQ(spec.NumDoubleActions(), 1 - kIntActions) << task_spec;
  EXPECT_DOUBLE_EQ(spec.discount_factor, 0.9);
}

// The action's size comes from the action's description, the state's from the state's: a state of
// two values and an action of one run through whole episodes.
TYPED_TEST(RLGlueAgentTypedTest, StateAndActionOfDifferentSizesEachKeepTheirOwn) {
  using S = typename TypeParam::State;
  using A = typename TypeParam::Action;
  std::uint16_t port = 0;
  Experiment<S, A> experiment(ListeningProxy<S, A>(port), std::make_unique<testing::MeasuredCorridor<S, A>>(2),
                              ExperimentConfig{.seed = 7, .parameters = {{"experiment.episodes", "1"}}});
  std::vector<std::string> lines;
  std::string task_spec;
  ScriptedAgent remote(port, wire::Role::kAgent, [&](ScriptedAgent& r) { ServeAsAgent<A>(r, lines, task_spec); });

  const RunResult result = experiment.Run();
  remote.Join();

  ASSERT_EQ(result.outcome, RunResult::Outcome::kCompleted) << result.error;
  EXPECT_EQ(remote.failure(), "");
  EXPECT_THAT(lines, ElementsAre("init", "start 0 2", "step -1 1 2", "end -1", "cleanup", "term"));
  const auto parsed = taskspec::Parse(task_spec);
  ASSERT_TRUE(std::holds_alternative<taskspec::TaskSpec>(parsed)) << task_spec;
  const auto& spec = std::get<taskspec::TaskSpec>(parsed);
  EXPECT_EQ(spec.NumIntObservations() + spec.NumDoubleObservations(), 2u) << task_spec;
  EXPECT_EQ(spec.NumIntActions() + spec.NumDoubleActions(), 1u) << task_spec;
}

TEST(RLGlueAgentTest, CutOffEpisodeSendsNoEndAndTheNextBeginsWithAgentStart) {
  std::uint16_t port = 0;
  auto experiment = CorridorExperiment<int, int>(ListeningProxy<int, int>(port), 10,
                                                 {{"experiment.episodes", "2"}, {"experiment.steps_per_episode", "2"}});
  std::vector<std::string> lines;
  std::string task_spec;
  ScriptedAgent remote(port, wire::Role::kAgent, [&](ScriptedAgent& r) { ServeAsAgent<int>(r, lines, task_spec); });

  const RunResult result = experiment->Run();
  remote.Join();

  ASSERT_EQ(result.outcome, RunResult::Outcome::kCompleted) << result.error;
  EXPECT_THAT(lines, ElementsAre("init", "start 0", "step -1 1", "start 0", "step -1 1",
                                 "cleanup", "term"));
}

TEST(RLGlueAgentTest, ReplyWithAnotherCodeEndsTheRunNamingTheRemoteAndBothCodes) {
  std::uint16_t port = 0;
  auto experiment = CorridorExperiment<int, int>(ListeningProxy<int, int>(port), 3, {{"experiment.episodes", "1"}});
  ScriptedAgent remote(port, wire::Role::kAgent, [](ScriptedAgent& r) {
    r.Expect<wire::AgentInit>();
    r.Reply(r.encoder().EncodeEmpty(wire::Code::kAgentInit));
    r.Expect<wire::AgentStart>();
    r.Reply(r.encoder().EncodeAbstractType(wire::Code::kAgentStep, testing::One<int>(1)));
  });

  const RunResult result = experiment->Run();
  remote.Join();

  ASSERT_EQ(result.outcome, RunResult::Outcome::kFailed);
  EXPECT_THAT(result.error, HasSubstr("remote agent at 127.0.0.1:"));
  EXPECT_THAT(result.error, HasSubstr("answered kAgentStart (5) with kAgentStep (6)"));
}

// A remote that answers the first kAgentStart with `action`; the run must fail with `expected`.
void ExpectActionRefused(const wire::AbstractType& action, const std::string& expected) {
  std::uint16_t port = 0;
  auto experiment = CorridorExperiment<int, int>(ListeningProxy<int, int>(port), 3, {{"experiment.episodes", "1"}});
  ScriptedAgent remote(port, wire::Role::kAgent, [&](ScriptedAgent& r) {
    r.Expect<wire::AgentInit>();
    r.Reply(r.encoder().EncodeEmpty(wire::Code::kAgentInit));
    r.Expect<wire::AgentStart>();
    r.Reply(r.encoder().EncodeAbstractType(wire::Code::kAgentStart, action));
  });

  const RunResult result = experiment->Run();
  remote.Join();

  ASSERT_EQ(result.outcome, RunResult::Outcome::kFailed);
  EXPECT_THAT(result.error, HasSubstr("remote agent at 127.0.0.1:"));
  EXPECT_THAT(result.error, HasSubstr(expected));
}

TEST(RLGlueAgentTest, TwoIntsForAOneDimensionalActionEndTheRun) {
  wire::AbstractType two_ints;
  two_ints.ints = {1, 0};
  ExpectActionRefused(two_ints,
                      "answered kAgentStart (5) with an action of 2 ints, 0 doubles and 0 chars, but the task spec it "
                      "was given declares 1 int and nothing else");
}

TEST(RLGlueAgentTest, DoublesForAnIntActionEndTheRun) {
  ExpectActionRefused(testing::One<double>(1.0), "an action of 0 ints, 1 double and 0 chars");
}

TEST(RLGlueAgentTest, DisconnectMidEpisodeFailsTheRunNamingTheRemoteAndKeepsTheRowsWritten) {
  const std::filesystem::path csv =
      std::filesystem::path(::testing::TempDir()) / "rlglue_agent_disconnect_episodes.csv";
  std::uint16_t port = 0;
  auto experiment = CorridorExperiment<int, int>(ListeningProxy<int, int>(port), 3, {{"experiment.episodes", "5"}});
  const ReportSources sources{.experiment = *experiment->Source("experiment"),
                              .agent = *experiment->Source("agent"),
                              .environment = *experiment->Source("environment")};
  CsvReport report(DefaultReportSpec(csv.string()), sources, csv);
  std::array<ExperimentObserver*, 1> observers{&report};
  std::vector<std::string> lines;
  std::string task_spec;
  // Three actions an episode: the 8th is the second step of episode 3.
  ScriptedAgent remote(port, wire::Role::kAgent, [&](ScriptedAgent& r) {
    ServeAsAgent<int>(r, lines, task_spec, AgentScriptOptions{.disconnect_at_action = 8});
  });

  const RunResult result = experiment->Run(observers);
  remote.Join();

  ASSERT_EQ(result.outcome, RunResult::Outcome::kFailed);
  EXPECT_THAT(result.error, HasSubstr("remote agent at 127.0.0.1:"));
  EXPECT_THAT(result.error, HasSubstr("closed the connection while rlglue agent proxy waited for the reply to "
                                      "kAgentStep (6)"));
  EXPECT_EQ(result.episodes_completed, 2);
  std::ifstream file(csv);
  const std::string content{std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>()};
  EXPECT_EQ(content, "episode,episode_length,episode_return\n1,3,-3\n2,3,-3\n");
}

TEST(RLGlueAgentTest, PresentationWithAStockRemoteThrowsNamingItsHelloAnswer) {
  std::uint16_t port = 0;
  auto experiment = CorridorExperiment<int, int>(ListeningProxy<int, int>(port), 3,
                                                 {{"experiment.episodes", "1"}, {"experiment.presentation_steps", "1"}});
  std::vector<std::string> lines;
  std::string task_spec;
  ScriptedAgent remote(port, wire::Role::kAgent, [&](ScriptedAgent& r) { ServeAsAgent<int>(r, lines, task_spec); });

  const RunResult result = experiment->Run();
  remote.Join();

  ASSERT_EQ(result.outcome, RunResult::Outcome::kFailed);
  EXPECT_THAT(result.error, HasSubstr("the remote agent at 127.0.0.1:"));
  EXPECT_THAT(result.error, HasSubstr("does not support policy presentation (it answered '' to 'rlbridge/1 hello'); "
                                      "run without presentation"));
  // Hello only when presentation needs its answer; the failed presentation still ends the session properly.
  EXPECT_THAT(lines, ElementsAre("init", "start 0", "message rlbridge/1 hello", "cleanup", "term"));
}

TEST(RLGlueAgentTest, PresentationWithAnRlbridgeRemoteFreezesAsksEachStateAndUnfreezesBeforeLearning) {
  std::uint16_t port = 0;
  auto experiment = CorridorExperiment<int, int>(ListeningProxy<int, int>(port), 2,
                                                 {{"experiment.episodes", "1"}, {"experiment.presentation_steps", "1"}});
  std::vector<std::string> lines;
  std::string task_spec;
  const AgentScriptOptions options{
      .control = ControlAnswers{.rlbridge_peer = true, .capabilities = "freeze-learning unfreeze-learning"}};
  ScriptedAgent remote(port, wire::Role::kAgent,
                       [&](ScriptedAgent& r) { ServeAsAgent<int>(r, lines, task_spec, options); });

  const RunResult result = experiment->Run();
  remote.Join();

  ASSERT_EQ(result.outcome, RunResult::Outcome::kCompleted) << result.error;
  EXPECT_EQ(remote.failure(), "");
  // Learning step 1, presentation at 0; learning step 2 (terminal), presentation at 1.
  EXPECT_THAT(lines, ElementsAre("init", "start 0", "message rlbridge/1 hello",                         //
                                 "message rlbridge/1 freeze-learning", "start 0",                      //
                                 "message rlbridge/1 unfreeze-learning", "step -1 1", "end -1",        //
                                 "message rlbridge/1 freeze-learning", "start 1", "cleanup", "term"));
}

TEST(RLGlueAgentTest, WithSeedRemoteSeedsAnRlbridgeRemoteFromItsOwnStreamBeforeInit) {
  std::uint16_t port = 0;
  auto experiment = CorridorExperiment<int, int>(ListeningProxy<int, int>(port), 1,
                                                 {{"experiment.episodes", "1"}, {"agent.seed_remote", "true"}});
  std::vector<std::string> lines;
  std::string task_spec;
  const AgentScriptOptions options{.control = ControlAnswers{.rlbridge_peer = true, .capabilities = "seed"}};
  ScriptedAgent remote(port, wire::Role::kAgent,
                       [&](ScriptedAgent& r) { ServeAsAgent<int>(r, lines, task_spec, options); });

  const RunResult result = experiment->Run();
  remote.Join();

  ASSERT_EQ(result.outcome, RunResult::Outcome::kCompleted) << result.error;
  // The experiment's seed 7 gives the agent stream "agent"; the proxy's first draw is the seed.
  SeededRng agent_stream(7, "agent");
  EXPECT_THAT(lines, ElementsAre("message rlbridge/1 hello",
                                 "message rlbridge/1 seed " + std::to_string(DrawSeed(agent_stream)), "init",
                                 "start 0", "end -1", "cleanup", "term"));
}

TEST(RLGlueAgentTest, AnEnvironmentHandshakeIsRefusedWithAClearError) {
  std::uint16_t port = 0;
  auto experiment = CorridorExperiment<int, int>(ListeningProxy<int, int>(port), 3, {{"experiment.episodes", "1"}});
  testing::ScriptedEnvironment remote(port, wire::Role::kEnvironment, [](testing::ScriptedEnvironment& r) {
    r.Next();  // the proxy closes instead of sending anything
  });

  const RunResult result = experiment->Run();
  remote.Join();

  ASSERT_EQ(result.outcome, RunResult::Outcome::kFailed);
  EXPECT_THAT(result.error, HasSubstr("connected as an RL-Glue environment (handshake kEnvironmentConnection (3)), "
                                      "but rlglue agent proxy waits for an RL-Glue agent"));
  EXPECT_THAT(remote.failure(), HasSubstr("closed the connection"));
}

TEST(RLGlueAgentTest, NoRemoteWithinTheAcceptTimeoutSaysWhereItListenedAndWhatToDo) {
  auto proxy = std::make_unique<RLGlueAgent<int, int>>();
  proxy->Parameters().Find("port")->SetText("0");
  proxy->Parameters().Find("accept_timeout")->SetText("0.05");
  const std::uint16_t port = proxy->Listen();
  auto experiment = CorridorExperiment<int, int>(std::move(proxy), 3, {{"experiment.episodes", "1"}});

  const RunResult result = experiment->Run();

  ASSERT_EQ(result.outcome, RunResult::Outcome::kFailed);
  EXPECT_THAT(result.error, HasSubstr("no remote RL-Glue agent connected to 127.0.0.1:" + std::to_string(port) +
                                      " within 0.05 s (accept_timeout); start the agent program with RLGLUE_PORT=" +
                                      std::to_string(port)));
}

TEST(RLGlueAgentTest, IsRegisteredAsRlglueForEveryProblemType) {
  const auto found = Registry::Instance().Find(ComponentKind::kAgent, "rlglue");
  ASSERT_EQ(found.size(), 3u);
  EXPECT_EQ(found[0].problem_type, (ProblemTypeOf<int, int>()));
  EXPECT_EQ(found[1].problem_type, (ProblemTypeOf<double, int>()));
  EXPECT_EQ(found[2].problem_type, (ProblemTypeOf<double, double>()));
}

}  // namespace
}  // namespace rlbridge::proxies
