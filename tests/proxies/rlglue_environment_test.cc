// RLGlueEnvironment against a scripted remote environment on loopback: the conversation a run
// causes for every problem type (ints, doubles, chars), and the errors a misbehaving or vanished
// remote ends the run with.
#include "proxies/rlglue_environment.h"

#include <array>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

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
using testing::ControlAnswers;
using testing::EnvironmentScriptOptions;
using testing::RightWalker;
using testing::ScriptedEnvironment;
using testing::ServeAsEnvironment;

template <class T>
const char* TypeWord() {
  return std::is_same_v<T, int> ? "INTS" : "DOUBLES";
}

// The remote corridor's task spec in the types of (S, A), with two chars in every observation.
template <class S, class A>
std::string CorridorTaskSpec() {
  return std::string("VERSION RL-Glue-3.0 PROBLEMTYPE episodic DISCOUNTFACTOR 0.9 OBSERVATIONS ") + TypeWord<S>() +
         " (0 3) CHARCOUNT 2 ACTIONS " + TypeWord<A>() + " (0 1) REWARDS (-1 -1) EXTRA scripted corridor";
}

// Position p as an S observation: p itself for ints, p + 0.25 for doubles (so a fraction crosses).
template <class S>
wire::AbstractType ObserveCorridor(int position) {
  wire::AbstractType observation;
  if constexpr (std::is_same_v<S, int>) {
    observation.ints = {position};
  } else {
    observation.doubles = {position + 0.25};
  }
  observation.chars = "ab";
  return observation;
}

template <class S, class A>
EnvironmentScriptOptions CorridorScript() {
  return {.task_spec = CorridorTaskSpec<S, A>(), .length = 3, .observe = &ObserveCorridor<S>};
}

template <class S, class A>
std::unique_ptr<RLGlueEnvironment<S, A>> ListeningProxy(std::uint16_t& port) {
  auto proxy = std::make_unique<RLGlueEnvironment<S, A>>();
  proxy->Parameters().Find("port")->SetText("0");
  proxy->Parameters().Find("accept_timeout")->SetText("30");
  port = proxy->Listen();
  return proxy;
}

template <class S, class A>
struct Rig {
  std::unique_ptr<Experiment<S, A>> experiment;
  RightWalker<S, A>* agent;
};

template <class S, class A>
Rig<S, A> WalkerExperiment(std::unique_ptr<RLGlueEnvironment<S, A>> proxy,
                           std::vector<std::pair<std::string, std::string>> parameters) {
  auto agent = std::make_unique<RightWalker<S, A>>();
  RightWalker<S, A>* walker = agent.get();
  return {std::make_unique<Experiment<S, A>>(std::move(agent), std::move(proxy),
                                             ExperimentConfig{.seed = 7, .parameters = std::move(parameters)}),
          walker};
}

template <class Pair>
class RLGlueEnvironmentTypedTest : public ::testing::Test {};
template <class S, class A>
struct Types {
  using State = S;
  using Action = A;
};
using ProblemTypes = ::testing::Types<Types<int, int>, Types<double, int>, Types<double, double>>;
TYPED_TEST_SUITE(RLGlueEnvironmentTypedTest, ProblemTypes);

TYPED_TEST(RLGlueEnvironmentTypedTest, RunsWholeEpisodesOnTheRemoteInItsOwnDataTypesIgnoringChars) {
  using S = typename TypeParam::State;
  using A = typename TypeParam::Action;
  std::uint16_t port = 0;
  Rig<S, A> rig = WalkerExperiment<S, A>(ListeningProxy<S, A>(port), {{"experiment.episodes", "2"}});
  std::vector<std::string> lines;
  const EnvironmentScriptOptions script = CorridorScript<S, A>();
  ScriptedEnvironment remote(port, wire::Role::kEnvironment,
                             [&](ScriptedEnvironment& r) { ServeAsEnvironment(r, lines, script); });

  const RunResult result = rig.experiment->Run();
  remote.Join();

  ASSERT_EQ(result.outcome, RunResult::Outcome::kCompleted) << result.error;
  EXPECT_EQ(remote.failure(), "");
  EXPECT_THAT(lines, ElementsAre("init",                                               //
                                 "start", "step 1", "step 1", "step 1",             //
                                 "start", "step 1", "step 1", "step 1", "cleanup", "term"));
  const auto& description = rig.agent->seen_description;
  ASSERT_EQ(description.state.Dimensionality(), 1u);
  EXPECT_EQ(description.state.dimensions[0].max, S{3});
  ASSERT_EQ(description.action.Dimensionality(), 1u);
  EXPECT_EQ(description.action.dimensions[0].max, A{1});
  EXPECT_DOUBLE_EQ(description.discount, 0.9);
  const S offset = std::is_same_v<S, int> ? S{0} : static_cast<S>(0.25);
  std::vector<S> seen;
  for (const State<S>& state : rig.agent->states) seen.push_back(state.SingleValue());
  EXPECT_THAT(seen, ElementsAre(0 + offset, 1 + offset, 2 + offset, 0 + offset, 1 + offset, 2 + offset));
  EXPECT_THAT(rig.agent->rewards, ElementsAre(-1, -1, -1, -1, -1, -1));
  EXPECT_THAT(rig.agent->terminal_flags, ElementsAre(false, false, true, false, false, true));
}

// A remote that answers kEnvInit with `task_spec`; the run of an (S, A) proxy must fail with `expected`.
template <class S, class A>
void ExpectTaskSpecRefused(const std::string& task_spec, const std::string& expected) {
  std::uint16_t port = 0;
  Rig<S, A> rig = WalkerExperiment<S, A>(ListeningProxy<S, A>(port), {{"experiment.episodes", "1"}});
  std::vector<std::string> lines;
  EnvironmentScriptOptions script = CorridorScript<S, A>();
  script.task_spec = task_spec;
  ScriptedEnvironment remote(port, wire::Role::kEnvironment,
                             [&](ScriptedEnvironment& r) { ServeAsEnvironment(r, lines, script); });

  const RunResult result = rig.experiment->Run();
  remote.Join();

  ASSERT_EQ(result.outcome, RunResult::Outcome::kFailed);
  EXPECT_THAT(result.error, HasSubstr("remote environment at 127.0.0.1:"));
  EXPECT_THAT(result.error, HasSubstr(expected));
  EXPECT_THAT(lines, ElementsAre("init"));
}

TEST(RLGlueEnvironmentTest, TaskSpecOfAnotherProblemTypeSaysWhatItGotAndWhatWasNeeded) {
  ExpectTaskSpecRefused<int, int>(CorridorTaskSpec<double, int>(),
                                  "its task spec declares 1 double observation");
  ExpectTaskSpecRefused<int, int>(CorridorTaskSpec<double, int>(),
                                  "which is not the (int state, int action) problem this run was built for");
}

TEST(RLGlueEnvironmentTest, TaskSpecThatIsNotVersion3IsAnError) {
  ExpectTaskSpecRefused<int, int>("sample task spec", "answered kEnvInit with");
  ExpectTaskSpecRefused<int, int>("VERSION RL-Glue-2.0 whatever", "which is not a Task Spec 3.0 (VERSION RL-Glue-2.0)");
}

TEST(RLGlueEnvironmentTest, ObservationOfAnotherDimensionalityEndsTheRun) {
  std::uint16_t port = 0;
  Rig<int, int> rig = WalkerExperiment<int, int>(ListeningProxy<int, int>(port), {{"experiment.episodes", "1"}});
  std::vector<std::string> lines;
  EnvironmentScriptOptions script = CorridorScript<int, int>();
  script.observe = [](int position) {
    wire::AbstractType observation;
    observation.ints = {position, position};
    return observation;
  };
  ScriptedEnvironment remote(port, wire::Role::kEnvironment,
                             [&](ScriptedEnvironment& r) { ServeAsEnvironment(r, lines, script); });

  const RunResult result = rig.experiment->Run();
  remote.Join();

  ASSERT_EQ(result.outcome, RunResult::Outcome::kFailed);
  EXPECT_THAT(result.error, HasSubstr("remote environment at 127.0.0.1:"));
  EXPECT_THAT(result.error, HasSubstr("answered kEnvStart (12) with an observation of 2 ints, 0 doubles and 0 chars, "
                                      "but its task spec declares 1 int"));
}

TEST(RLGlueEnvironmentTest, ReplyWithAnotherCodeEndsTheRunNamingTheRemoteAndBothCodes) {
  std::uint16_t port = 0;
  Rig<int, int> rig = WalkerExperiment<int, int>(ListeningProxy<int, int>(port), {{"experiment.episodes", "1"}});
  const std::string task_spec = CorridorTaskSpec<int, int>();
  ScriptedEnvironment remote(port, wire::Role::kEnvironment, [&](ScriptedEnvironment& r) {
    r.Expect<wire::EnvInit>();
    r.Reply(r.encoder().EncodeString(wire::Code::kEnvInit, task_spec));
    r.Expect<wire::EnvStart>();
    r.Reply(r.encoder().EncodeStepResult(wire::Code::kEnvStep, 0, -1, ObserveCorridor<int>(0)));
  });

  const RunResult result = rig.experiment->Run();
  remote.Join();

  ASSERT_EQ(result.outcome, RunResult::Outcome::kFailed);
  EXPECT_THAT(result.error, HasSubstr("remote environment at 127.0.0.1:"));
  EXPECT_THAT(result.error, HasSubstr("answered kEnvStart (12) with kEnvStep (13)"));
}

TEST(RLGlueEnvironmentTest, DisconnectMidEpisodeFailsTheRunNamingTheRemoteAndKeepsTheRowsWritten) {
  const std::filesystem::path csv =
      std::filesystem::path(::testing::TempDir()) / "rlglue_environment_disconnect_episodes.csv";
  std::uint16_t port = 0;
  Rig<int, int> rig = WalkerExperiment<int, int>(ListeningProxy<int, int>(port), {{"experiment.episodes", "5"}});
  Experiment<int, int>& experiment = *rig.experiment;
  const ReportSources sources{.experiment = *experiment.Source("experiment"),
                              .agent = *experiment.Source("agent"),
                              .environment = *experiment.Source("environment")};
  CsvReport report(DefaultReportSpec(csv.string()), sources, csv);
  std::array<ExperimentObserver*, 1> observers{&report};
  std::vector<std::string> lines;
  EnvironmentScriptOptions script = CorridorScript<int, int>();
  script.disconnect_at_step = 5;  // the second step of episode 2
  ScriptedEnvironment remote(port, wire::Role::kEnvironment,
                             [&](ScriptedEnvironment& r) { ServeAsEnvironment(r, lines, script); });

  const RunResult result = experiment.Run(observers);
  remote.Join();

  ASSERT_EQ(result.outcome, RunResult::Outcome::kFailed);
  EXPECT_THAT(result.error, HasSubstr("remote environment at 127.0.0.1:"));
  EXPECT_THAT(result.error, HasSubstr("closed the connection while rlglue environment proxy waited for the reply to "
                                      "kEnvStep (13)"));
  EXPECT_EQ(result.episodes_completed, 1);
  std::ifstream file(csv);
  const std::string content{std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>()};
  EXPECT_EQ(content, "episode,episode_length,episode_return\n1,3,-3\n");
}

TEST(RLGlueEnvironmentTest, OnlyTerminalFlagOneEndsTheEpisode) {
  std::uint16_t port = 0;
  Rig<int, int> rig = WalkerExperiment<int, int>(ListeningProxy<int, int>(port), {{"experiment.episodes", "1"}});
  const std::string task_spec = CorridorTaskSpec<int, int>();
  ScriptedEnvironment remote(port, wire::Role::kEnvironment, [&](ScriptedEnvironment& r) {
    r.Expect<wire::EnvInit>();
    r.Reply(r.encoder().EncodeString(wire::Code::kEnvInit, task_spec));
    r.Expect<wire::EnvStart>();
    r.Reply(r.encoder().EncodeAbstractType(wire::Code::kEnvStart, ObserveCorridor<int>(0)));
    r.Expect<wire::EnvStep>();
    // The reference core treats any flag but 1 as "not terminal" (PROTOCOL.md §7).
    r.Reply(r.encoder().EncodeStepResult(wire::Code::kEnvStep, 2, -1, ObserveCorridor<int>(1)));
    r.Expect<wire::EnvStep>();
    // dotRL's served environments send an empty observation with the terminal step.
    r.Reply(r.encoder().EncodeStepResult(wire::Code::kEnvStep, 1, 0, wire::AbstractType{}));
    r.Expect<wire::EnvCleanup>();
    r.Reply(r.encoder().EncodeEmpty(wire::Code::kEnvCleanup));
    r.Expect<wire::Term>();
  });

  const RunResult result = rig.experiment->Run();
  remote.Join();

  ASSERT_EQ(result.outcome, RunResult::Outcome::kCompleted) << result.error;
  EXPECT_EQ(remote.failure(), "");
  EXPECT_THAT(rig.agent->terminal_flags, ElementsAre(false, true));
  EXPECT_THAT(rig.agent->rewards, ElementsAre(-1, 0));
}

TEST(RLGlueEnvironmentTest, WithSeedRemoteSeedsAnRlbridgeRemoteFromItsOwnStreamBeforeInit) {
  std::uint16_t port = 0;
  Rig<int, int> rig = WalkerExperiment<int, int>(ListeningProxy<int, int>(port),
                                                 {{"experiment.episodes", "1"}, {"environment.seed_remote", "true"}});
  std::vector<std::string> lines;
  EnvironmentScriptOptions script = CorridorScript<int, int>();
  script.length = 1;
  script.control = ControlAnswers{.rlbridge_peer = true, .capabilities = "seed"};
  ScriptedEnvironment remote(port, wire::Role::kEnvironment,
                             [&](ScriptedEnvironment& r) { ServeAsEnvironment(r, lines, script); });

  const RunResult result = rig.experiment->Run();
  remote.Join();

  ASSERT_EQ(result.outcome, RunResult::Outcome::kCompleted) << result.error;
  SeededRng environment_stream(7, "environment");
  EXPECT_THAT(lines, ElementsAre("message rlbridge/1 hello",
                                 "message rlbridge/1 seed " + std::to_string(DrawSeed(environment_stream)), "init",
                                 "start", "step 1", "cleanup", "term"));
}

TEST(RLGlueEnvironmentTest, AnAgentHandshakeIsRefusedWithAClearError) {
  std::uint16_t port = 0;
  Rig<int, int> rig = WalkerExperiment<int, int>(ListeningProxy<int, int>(port), {{"experiment.episodes", "1"}});
  testing::ScriptedAgent remote(port, wire::Role::kAgent, [](testing::ScriptedAgent& r) {
    r.Next();  // the proxy closes instead of sending anything
  });

  const RunResult result = rig.experiment->Run();
  remote.Join();

  ASSERT_EQ(result.outcome, RunResult::Outcome::kFailed);
  EXPECT_THAT(result.error, HasSubstr("connected as an RL-Glue agent (handshake kAgentConnection (2)), but rlglue "
                                      "environment proxy waits for an RL-Glue environment"));
  EXPECT_THAT(result.error, HasSubstr("needs --agent rlglue"));
}

TEST(RLGlueEnvironmentTest, CloneForPresentationThrowsExplainingANativeEnvironmentIsNeeded) {
  RLGlueEnvironment<int, int> environment;
  try {
    environment.Clone();
    FAIL() << "Clone returned";
  } catch (const std::runtime_error& error) {
    EXPECT_THAT(error.what(), HasSubstr("a remote environment cannot be copied"));
    EXPECT_THAT(error.what(), HasSubstr("present with a native environment"));
  }
}

TEST(RLGlueEnvironmentTest, IsRegisteredAsRlglueForEveryProblemType) {
  const auto found = Registry::Instance().Find(ComponentKind::kEnvironment, "rlglue");
  ASSERT_EQ(found.size(), 3u);
  EXPECT_EQ(found[0].problem_type, (ProblemTypeOf<int, int>()));
  EXPECT_EQ(found[1].problem_type, (ProblemTypeOf<double, int>()));
  EXPECT_EQ(found[2].problem_type, (ProblemTypeOf<double, double>()));
}

}  // namespace
}  // namespace rlbridge::proxies
