// `rlbridge check` as a user runs it: the real binary on port 0 against real components (the
// independent Python peer, our own serve-agent / serve-env / experiment, and deliberately broken
// peers from broken_peer.py), asserting the exit status and the rows of its --json report.
#include <cstdint>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tests/check/check_process.h"

namespace rlbridge::conformance::testing {
namespace {

const std::string kPeer = RLBRIDGE_PEER_SCRIPT;
const std::string kBroken = RLBRIDGE_BROKEN_PEER_SCRIPT;
const std::string kPython = RLBRIDGE_PYTHON;

std::vector<std::string> Peer(const std::vector<std::string>& args, std::uint16_t port) {
  std::vector<std::string> argv{kPython, kPeer};
  argv.insert(argv.end(), args.begin(), args.end());
  argv.insert(argv.end(), {"--port", std::to_string(port)});
  return argv;
}

std::vector<std::string> Broken(const std::string& mode, std::uint16_t port) {
  return {kPython, kBroken, mode, "--port", std::to_string(port)};
}

std::vector<std::string> Rlbridge(const std::vector<std::string>& args, std::uint16_t port) {
  std::vector<std::string> argv{RLBRIDGE_BINARY};
  argv.insert(argv.end(), args.begin(), args.end());
  argv.insert(argv.end(), {"--port", std::to_string(port)});
  return argv;
}

void ExpectNoFailure(const CheckRun& run) {
  ASSERT_TRUE(run.report.is_object()) << run.Table();
  EXPECT_EQ(run.exit_code, 0) << run.Table();
  EXPECT_TRUE(run.report["passed"].get<bool>()) << run.Table();
  for (const auto& row : run.report["checks"]) EXPECT_NE(row["result"], "FAIL") << run.Table();
}

void ExpectRow(const CheckRun& run, const std::string& name, const std::string& result, const std::string& why_part) {
  const auto row = run.Row(name);
  ASSERT_FALSE(row.empty()) << "no row '" << name << "'\n" << run.Table();
  EXPECT_EQ(row["result"], result) << run.Table();
  EXPECT_NE(row["why"].get<std::string>().find(why_part), std::string::npos)
      << "'" << name << "' why lacks '" << why_part << "'\n" << run.Table();
}

// ---- Components that conform.

TEST(CheckAgent, PythonRandomAgentPassesEveryCheck) {
  const CheckRun run = RunCheck("agent", {}, [](std::uint16_t port) { return Peer({"agent", "--kind", "random"}, port); });
  ExpectNoFailure(run);
  ExpectRow(run, "600 KB observation", "PASS", "600012 bytes");
  ExpectRow(run, "extreme doubles in observations", "PASS", "at the spec's bounds and at -0 and the smallest denormal");
  ExpectRow(run, "extreme doubles in observations", "PASS", "[-1.5], [1.5], [-0], [4.9406564584124654e-324]");
  // The Python peer echoes messages, so its UTF-8 replies are exercised, and it answers kRLTerm as the C codec does.
  ExpectRow(run, "agent_message UTF-8", "PASS", "valid UTF-8");
  ExpectRow(run, "kRLTerm answer", "PASS", "answered 35, 0");
  EXPECT_EQ(run.report["checks"].size(), 17u) << run.Table();
}

TEST(CheckAgent, PythonRandomAgentTakesTheWidenedExtremes) {
  const CheckRun run = RunCheck("agent", {"--widen-extremes"},
                                [](std::uint16_t port) { return Peer({"agent", "--kind", "random"}, port); });
  ExpectNoFailure(run);
  ExpectRow(run, "extreme ints in observations", "PASS", "-2147483648, 2147483647");
  ExpectRow(run, "extreme doubles in observations", "PASS", "nan");
  ExpectRow(run, "extreme rewards", "PASS", "beyond REWARDS");
}

TEST(CheckEnvironment, PythonChainEnvironmentPassesEveryCheck) {
  const CheckRun run = RunCheck("environment", {}, [](std::uint16_t port) { return Peer({"environment"}, port); });
  ExpectNoFailure(run);
  ExpectRow(run, "env_init", "PASS", "a Task Spec 3.0 our parser reads");
  ExpectRow(run, "env_step to terminal", "PASS", "terminal 1 at step");
  ExpectRow(run, "600 KB action", "PASS", "answered 13");
  ExpectRow(run, "close after kRLTerm", "PASS", "closed");
}

TEST(CheckExperiment, PythonScriptAllPassesAndEveryCommandIsExercised) {
  const CheckRun run =
      RunCheck("experiment", {}, [](std::uint16_t port) { return Peer({"experiment", "--script", "all"}, port); });
  ExpectNoFailure(run);
  ExpectRow(run, "commands exercised", "PASS", "kRLAgentEnd x1");
  EXPECT_EQ(run.Row("commands exercised")["why"].get<std::string>().find("not exercised: kRLInit"), std::string::npos);
}

TEST(CheckExperiment, PythonEpisodesWithTermEndsWithTerm) {
  const CheckRun run = RunCheck(
      "experiment", {}, [](std::uint16_t port) { return Peer({"experiment", "--episodes", "2", "--term"}, port); });
  ExpectNoFailure(run);
  ExpectRow(run, "session end", "PASS", "kRLTerm");
  ExpectRow(run, "commands exercised", "PASS", "kRLEpisode x2");
}

// ---- Our own daemons.

// The default task spec mixes int and double observations: a served agent reads them as a double
// state (ints first), so the (double state, int action) random agent takes the whole battery.
TEST(CheckAgent, ServeAgentRandomPassesTheDefaultBattery) {
  const CheckRun run =
      RunCheck("agent", {}, [](std::uint16_t port) { return Rlbridge({"serve-agent", "random"}, port); });
  ExpectNoFailure(run);
  ExpectRow(run, "extreme ints in observations", "PASS", "");
  ExpectRow(run, "600 KB observation", "PASS", "");
}

TEST(CheckAgent, ServeAgentRandomPassesWithAnIntTaskSpec) {
  // An int-only spec exercises everything but the double observations (SKIP, not FAIL).
  const CheckRun run = RunCheck(
      "agent",
      {"--task-spec", "VERSION RL-Glue-3.0 PROBLEMTYPE episodic DISCOUNTFACTOR 0.9 OBSERVATIONS INTS (0 4) (-10 10) "
                      "ACTIONS INTS (0 3) REWARDS (-1 1) EXTRA rlbridge check"},
      [](std::uint16_t port) { return Rlbridge({"serve-agent", "random", "--problem-type", "int-int"}, port); });
  ExpectNoFailure(run);
  ExpectRow(run, "600 KB observation", "PASS", "150000 ints");
  ExpectRow(run, "extreme doubles in observations", "SKIP", "no double observations");
}

// The neural actor-critics served for continuous task specs: their inputs are normalised by the
// observation bounds (the spec gives no averages), and every nominal check passes.
TEST(CheckAgent, ServedNeuralActorCriticPassesWithAContinuousStateTaskSpec) {
  const CheckRun run = RunCheck(
      "agent",
      {"--task-spec", "VERSION RL-Glue-3.0 PROBLEMTYPE episodic DISCOUNTFACTOR 0.95 OBSERVATIONS DOUBLES (-2.4 2.4) "
                      "(-10 10) (-1 1) ACTIONS INTS (0 3) REWARDS (-1 1) EXTRA rlbridge check"},
      [](std::uint16_t port) { return Rlbridge({"serve-agent", "actor-critic"}, port); });
  ExpectNoFailure(run);
  ExpectRow(run, "agent_init", "PASS", "");
  ExpectRow(run, "extreme doubles in observations", "PASS", "");
}

TEST(CheckAgent, ServedGaussianActorCriticPassesWithAContinuousTaskSpec) {
  const CheckRun run = RunCheck(
      "agent",
      {"--task-spec", "VERSION RL-Glue-3.0 PROBLEMTYPE episodic DISCOUNTFACTOR 0.95 OBSERVATIONS DOUBLES (-3.2 3.2) "
                      "(-8 8) ACTIONS DOUBLES (-50 50) (-2 2) REWARDS (-100 10) EXTRA rlbridge check"},
      [](std::uint16_t port) { return Rlbridge({"serve-agent", "actor-critic"}, port); });
  ExpectNoFailure(run);
  ExpectRow(run, "agent_init", "PASS", "");
  ExpectRow(run, "extreme doubles in observations", "PASS", "");
}

// ACER served for both action kinds passes every nominal check too; its replay memory takes the
// extreme observations in and replays them (replay_intensity 3).
TEST(CheckAgent, ServedAcerPassesWithDiscreteAndContinuousActionTaskSpecs) {
  for (const char* actions : {"INTS (0 3)", "DOUBLES (-50 50) (-2 2)"}) {
    const CheckRun run = RunCheck(
        "agent",
        {"--task-spec", std::string("VERSION RL-Glue-3.0 PROBLEMTYPE episodic DISCOUNTFACTOR 0.95 OBSERVATIONS DOUBLES "
                                    "(-2.4 2.4) (-10 10) ACTIONS ") + actions + " REWARDS (-1 1) EXTRA rlbridge check"},
        [](std::uint16_t port) { return Rlbridge({"serve-agent", "acer", "--agent.replay_intensity", "3"}, port); });
    ExpectNoFailure(run);
    ExpectRow(run, "agent_init", "PASS", "");
    ExpectRow(run, "extreme doubles in observations", "PASS", "");
  }
}

TEST(CheckEnvironment, ServeEnvGridPasses) {
  const CheckRun run = RunCheck("environment", {}, [](std::uint16_t port) { return Rlbridge({"serve-env", "grid"}, port); });
  ExpectNoFailure(run);
  ExpectRow(run, "env_step to terminal", "PASS", "kEnvStep (13)");
}

TEST(CheckExperiment, RlbridgeExperimentPasses) {
  const CheckRun run =
      RunCheck("experiment", {}, [](std::uint16_t port) { return Rlbridge({"experiment", "--episodes", "3"}, port); });
  ExpectNoFailure(run);
  ExpectRow(run, "commands exercised", "PASS", "kRLInit x1");
}

// ---- Extreme values are the task spec's own bounds.

// The served Q-learning agent refuses a state outside the range agent_init described, so it takes
// the extreme values only if they agree with the spec.
const std::string kGridSizedSpec =
    "VERSION RL-Glue-3.0 PROBLEMTYPE episodic DISCOUNTFACTOR 0.9 OBSERVATIONS INTS (0 49) ACTIONS INTS (0 3) "
    "REWARDS (-1 1)";

TEST(CheckAgent, ExtremeObservationsAreTheTaskSpecsOwnBounds) {
  const CheckRun run = RunCheck("agent", {"--task-spec", kGridSizedSpec},
                                [](std::uint16_t port) { return Rlbridge({"serve-agent", "q-learning"}, port); });
  ExpectNoFailure(run);
  ExpectRow(run, "extreme ints in observations", "PASS", "at the spec's bounds, [0], [49]");
  EXPECT_EQ(run.Row("extreme ints in observations")["why"].get<std::string>().find("2147483648"), std::string::npos)
      << run.Table();
  ExpectRow(run, "extreme rewards", "PASS", "-1, 1, -0");
}

TEST(CheckAgent, WidenExtremesSendsTheInt32LimitsAsAProbe) {
  const CheckRun run = RunCheck("agent", {"--task-spec", kGridSizedSpec, "--widen-extremes"},
                                [](std::uint16_t port) { return Rlbridge({"serve-agent", "q-learning"}, port); });
  ExpectNoFailure(run);
  ExpectRow(run, "extreme ints in observations", "REFUSED", "the component closed the connection");
  ExpectRow(run, "agent_message UTF-8", "PASS", "");
}

// ---- A dropped connection scores the same in both batteries: a close in answer to a probe
// beyond the spec is REFUSED, the probes run after every nominal check, the empty one last.

TEST(CheckEnvironment, EnvironmentDyingOnTheEmptyActionIsRefusedAfterEveryOtherCheckRan) {
  const CheckRun run =
      RunCheck("environment", {}, [](std::uint16_t port) { return Broken("crash-on-empty-action", port); });
  ExpectNoFailure(run);
  ExpectRow(run, "env_message UTF-8", "PASS", "");
  ExpectRow(run, "extreme action values", "PASS", "answered 13");
  ExpectRow(run, "600 KB action", "PASS", "answered 13");
  ExpectRow(run, "empty action", "REFUSED", "the component closed the connection");
  ExpectRow(run, "kRLTerm answer", "SKIP", "'empty action' ended the session");
}

TEST(CheckAgent, AgentDyingOnTheEmptyObservationIsRefusedAfterEveryOtherCheckRan) {
  const CheckRun run =
      RunCheck("agent", {}, [](std::uint16_t port) { return Broken("crash-on-empty-observation", port); });
  ExpectNoFailure(run);
  ExpectRow(run, "extreme rewards", "PASS", "");
  ExpectRow(run, "600 KB observation", "PASS", "600012 bytes");
  ExpectRow(run, "empty observation", "REFUSED", "the component closed the connection");
  ExpectRow(run, "kRLTerm answer", "SKIP", "'empty observation' ended the session");
}

TEST(CheckAgent, CloseInAnswerToANominalRequestFails) {
  const CheckRun run = RunCheck("agent", {}, [](std::uint16_t port) { return Broken("close-on-end", port); });
  EXPECT_EQ(run.exit_code, 1) << run.Table();
  ExpectRow(run, "agent_end", "FAIL", "closed the connection instead of answering");
  ExpectRow(run, "agent_cleanup", "SKIP", "'agent_end' ended the session");
}

TEST(CheckEnvironment, ServedGridRefusesTheExtremeActionsAndPassesTheRest) {
  const CheckRun run = RunCheck("environment", {}, [](std::uint16_t port) { return Rlbridge({"serve-env", "grid"}, port); });
  ExpectNoFailure(run);
  ExpectRow(run, "env_message UTF-8", "PASS", "");
  ExpectRow(run, "extreme action values", "REFUSED", "the component closed the connection");
}

// ---- Components that do not conform: the specific check fails, saying why.

TEST(CheckAgent, WrongReplyCodeToAgentStepFailsAgentStep) {
  const CheckRun run = RunCheck("agent", {}, [](std::uint16_t port) { return Broken("wrong-step-code", port); });
  EXPECT_EQ(run.exit_code, 1) << run.Table();
  ExpectRow(run, "agent_start", "PASS", "answered 5");
  ExpectRow(run, "agent_step x5", "FAIL", "got kAgentStart (5)");
  ExpectRow(run, "agent_step x5", "FAIL", "expected code kAgentStep (6)");
}

TEST(CheckAgent, JavaStyleUtf16StringLengthsFailTheUtf8Message) {
  const CheckRun run = RunCheck("agent", {}, [](std::uint16_t port) { return Broken("java-utf16", port); });
  EXPECT_EQ(run.exit_code, 1) << run.Table();
  ExpectRow(run, "agent_message 100 KB", "PASS", "102400 ASCII bytes");
  ExpectRow(run, "agent_message UTF-8", "FAIL", "Java codec");
  ExpectRow(run, "extreme ints in observations", "SKIP", "'agent_message UTF-8' ended the session");
}

TEST(CheckAgent, HungAgentFailsTheStepAndSkipsTheRest) {
  const CheckRun run =
      RunCheck("agent", {"--reply-timeout", "0.5"}, [](std::uint16_t port) { return Broken("hang-on-step", port); });
  EXPECT_EQ(run.exit_code, 1) << run.Table();
  ExpectRow(run, "agent_step x5", "FAIL", "no reply");
  ExpectRow(run, "kRLTerm answer", "SKIP", "'agent_step x5' ended the session");
}

TEST(CheckEnvironment, TerminalFlagOtherThanZeroOrOneFails) {
  const CheckRun run = RunCheck("environment", {}, [](std::uint16_t port) { return Broken("terminal-two", port); });
  EXPECT_EQ(run.exit_code, 1) << run.Table();
  ExpectRow(run, "env_start", "PASS", "answered 12");
  ExpectRow(run, "env_step to terminal", "FAIL", "terminal = 2");
}

TEST(CheckExperiment, UndefinedRequestCodeFails) {
  const CheckRun run = RunCheck("experiment", {}, [](std::uint16_t port) { return Broken("unknown-code", port); });
  EXPECT_EQ(run.exit_code, 1) << run.Table();
  ExpectRow(run, "codes defined", "FAIL", "99");
  ExpectRow(run, "commands exercised", "PASS", "kRLInit x1");
}

TEST(CheckExperiment, StepBeforeStartIsAWarningNotAFailure) {
  const CheckRun run = RunCheck("experiment", {}, [](std::uint16_t port) { return Broken("step-first", port); });
  ExpectNoFailure(run);
  ASSERT_EQ(run.report["notes"].size(), 1u) << run.report.dump(2);
  EXPECT_NE(run.report["notes"][0].get<std::string>().find("warning: RL_step with no episode in progress"),
            std::string::npos)
      << run.report.dump(2);
}

TEST(CheckAgent, EnvironmentConnectingToAnAgentCheckFailsTheHandshake) {
  const CheckRun run = RunCheck("agent", {}, [](std::uint16_t port) { return Peer({"environment"}, port); });
  EXPECT_EQ(run.exit_code, 1) << run.Table();
  ExpectRow(run, "handshake", "FAIL", "kEnvironmentConnection (3)");
  ExpectRow(run, "agent_init", "SKIP", "not run");
}

}  // namespace
}  // namespace rlbridge::conformance::testing
