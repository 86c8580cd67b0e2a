// CoreServer in-process over loopback with scripted typed peers: relaying, session grouping,
// the end of a session (normal and on faults of each kind), and that one session's trouble
// leaves the others alone. Every wait is for an event (a frame, a close, a log line).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "codec/wire/format.h"
#include "tests/net/server_unit_peer.h"

namespace rlbridge::net::testing {
namespace {

using wire::Role;

std::string SessionPayload(const std::string& name) { return name.empty() ? "" : "session=" + name; }

// One experiment, agent and environment; connected env, agent, experiment in that order.
struct Trio {
  Trio(std::uint16_t port, const std::string& name = "")
      : env(port, Role::kEnvironment, SessionPayload(name)),
        agent(port, Role::kAgent, SessionPayload(name)),
        experiment(port, Role::kExperiment, SessionPayload(name)) {}

  void Init(const std::string& task_spec = "spec") {
    ASSERT_TRUE(experiment.Send(wire::RLInit{}));
    ASSERT_TRUE(std::holds_alternative<wire::EnvInit>(env.Expect<wire::EnvRequest>()));
    env.Send(wire::EnvInitTaskSpec{task_spec});
    auto init = agent.Expect<wire::AgentRequest>();
    ASSERT_TRUE(std::holds_alternative<wire::AgentInit>(init));
    EXPECT_EQ(std::get<wire::AgentInit>(init).task_spec, task_spec);
    agent.Send(wire::AgentInitDone{});
    auto reply = experiment.Expect<wire::ExperimentReply>();
    ASSERT_TRUE(std::holds_alternative<wire::RLInitReply>(reply));
    EXPECT_EQ(std::get<wire::RLInitReply>(reply).task_spec, task_spec);
  }

  void Start() {
    experiment.Send(wire::RLStart{});
    ASSERT_TRUE(std::holds_alternative<wire::EnvStart>(env.Expect<wire::EnvRequest>()));
    env.Send(wire::EnvStartObservation{Ints({0})});
    ASSERT_TRUE(std::holds_alternative<wire::AgentStart>(agent.Expect<wire::AgentRequest>()));
    agent.Send(wire::AgentStartAction{Ints({1})});
    ASSERT_TRUE(std::holds_alternative<wire::RLStartReply>(experiment.Expect<wire::ExperimentReply>()));
  }

  // One non-terminal RL_step; the environment observes `observation`.
  void Step(std::int32_t observation) {
    experiment.Send(wire::RLStep{});
    ASSERT_TRUE(std::holds_alternative<wire::EnvStep>(env.Expect<wire::EnvRequest>()));
    env.Send(wire::EnvStepResult{0, 0.5, Ints({observation})});
    ASSERT_TRUE(std::holds_alternative<wire::AgentStep>(agent.Expect<wire::AgentRequest>()));
    agent.Send(wire::AgentStepAction{Ints({1})});
    auto reply = experiment.Expect<wire::ExperimentReply>();
    ASSERT_TRUE(std::holds_alternative<wire::RLStepReply>(reply));
    EXPECT_EQ(std::get<wire::RLStepReply>(reply).observation, Ints({observation}));
  }

  // What the reference does at a normal end, seen from each peer.
  void ExpectNormalEnd() {
    EXPECT_TRUE(agent.TermThenClose());
    EXPECT_TRUE(env.TermThenClose());
    EXPECT_TRUE(experiment.ClosedByServer());
  }

  Peer env, agent, experiment;
};

class ServerSessionTest : public ::testing::Test {
 protected:
  LogCapture capture;
  CapturedLog& log = capture.log();
};

TEST_F(ServerSessionTest, RelaysAFullExchangeAndEndsWithTermWhenTheExperimentCloses) {
  ServerThread server;
  Trio trio(server.port());
  trio.Init();
  trio.Start();
  trio.Step(1);
  trio.experiment.Send(wire::RLNumSteps{});
  EXPECT_EQ(std::get<wire::RLNumStepsReply>(trio.experiment.Expect<wire::ExperimentReply>()).num_steps, 2);
  trio.experiment.Close();
  EXPECT_TRUE(trio.agent.TermThenClose());
  EXPECT_TRUE(trio.env.TermThenClose());
}

// PROTOCOL.md §8: at a normal end the reference sends kRLTerm to the agent, then to the environment.
// The kernel's arrival stamps on the two connections give the order the peers received it in.
TEST_F(ServerSessionTest, AtANormalEndTheAgentReceivesKRLTermBeforeTheEnvironment) {
  ServerThread server;
  Trio trio(server.port());
  trio.agent.StampArrivals();  // early: the kernel may turn stamping on a moment after it is asked
  trio.env.StampArrivals();
  trio.Init();
  trio.experiment.Close();
  std::int32_t agent_code = 0, env_code = 0;
  const std::int64_t agent_at = trio.agent.NextArrivalNanoseconds(agent_code);
  const std::int64_t env_at = trio.env.NextArrivalNanoseconds(env_code);
  EXPECT_EQ(agent_code, wire::ToInt(wire::Code::kRLTerm));
  EXPECT_EQ(env_code, wire::ToInt(wire::Code::kRLTerm));
  ASSERT_GT(agent_at, 0) << "no arrival stamp on the agent's kRLTerm";
  ASSERT_GT(env_at, 0) << "no arrival stamp on the environment's kRLTerm";
  EXPECT_LT(agent_at, env_at) << "the environment received kRLTerm " << agent_at - env_at << " ns before the agent";
  EXPECT_TRUE(trio.agent.ClosedByServer());
  EXPECT_TRUE(trio.env.ClosedByServer());
}

TEST_F(ServerSessionTest, ExperimentMayConnectFirstAndSendBeforeTheOthersArrive) {
  ServerThread server;
  Peer experiment(server.port(), Role::kExperiment, "payload the reference reads and discards");
  ASSERT_TRUE(experiment.Send(wire::RLInit{}));
  Peer agent(server.port(), Role::kAgent);
  Peer env(server.port(), Role::kEnvironment);
  ASSERT_TRUE(std::holds_alternative<wire::EnvInit>(env.Expect<wire::EnvRequest>()));
  env.Send(wire::EnvInitTaskSpec{"early"});
  ASSERT_TRUE(std::holds_alternative<wire::AgentInit>(agent.Expect<wire::AgentRequest>()));
  agent.Send(wire::AgentInitDone{});
  EXPECT_EQ(std::get<wire::RLInitReply>(experiment.Expect<wire::ExperimentReply>()).task_spec, "early");
}

TEST_F(ServerSessionTest, PipelinedExperimentRequestsAreAnsweredInOrder) {
  ServerThread server;
  Trio trio(server.port());
  trio.Init();
  wire::Encoder encoder;
  std::vector<std::uint8_t> three;
  for (auto request : {wire::ExperimentRequest{wire::RLNumSteps{}}, wire::ExperimentRequest{wire::RLNumEpisodes{}},
                       wire::ExperimentRequest{wire::RLReturn{}}}) {
    auto frame = encoder.Encode(request);
    three.insert(three.end(), frame.begin(), frame.end());
  }
  ASSERT_TRUE(trio.experiment.SendBytes(three));
  EXPECT_TRUE(std::holds_alternative<wire::RLNumStepsReply>(trio.experiment.Expect<wire::ExperimentReply>()));
  EXPECT_TRUE(std::holds_alternative<wire::RLNumEpisodesReply>(trio.experiment.Expect<wire::ExperimentReply>()));
  EXPECT_TRUE(std::holds_alternative<wire::RLReturnReply>(trio.experiment.Expect<wire::ExperimentReply>()));
}

TEST_F(ServerSessionTest, ExperimentTermIsAnsweredThenAgentAndEnvironmentGetTerm) {
  ServerThread server;
  Trio trio(server.port());
  trio.Init();
  trio.experiment.Send(wire::RLTerm{});
  EXPECT_TRUE(std::holds_alternative<wire::RLTermReply>(trio.experiment.Expect<wire::ExperimentReply>()));
  trio.ExpectNormalEnd();
}

TEST_F(ServerSessionTest, SilentConnectionDoesNotBlockASession) {
  ServerOptions options;
  options.handshake_timeout = std::chrono::hours(1);  // the session must not depend on it firing
  ServerThread server(options);
  Peer silent(server.port(), std::nullopt);
  Trio trio(server.port());
  trio.Init();
  trio.Start();
}

TEST_F(ServerSessionTest, SilentConnectionIsClosedAtTheHandshakeDeadlineAndLogged) {
  ServerOptions options;
  options.handshake_timeout = std::chrono::milliseconds(20);
  ServerThread server(options);
  Peer silent(server.port(), std::nullopt);
  EXPECT_TRUE(silent.ClosedByServer());
  EXPECT_TRUE(log.WaitFor("sent no handshake within 20 ms"));
  EXPECT_TRUE(log.Contains(silent.address()));
}

TEST_F(ServerSessionTest, UnknownConnectionTypeIsClosedWithoutAffectingOthers) {
  ServerThread server;
  Trio trio(server.port());
  Peer odd(server.port(), std::nullopt);
  odd.Send(wire::Connect{7, ""});
  EXPECT_TRUE(odd.ClosedByServer());
  trio.Init();
  EXPECT_TRUE(log.Contains(odd.address(), "connection closed"));
}

TEST_F(ServerSessionTest, SecondAnonymousAgentWaitsForTheNextSessionInsteadOfReplacingTheFirst) {
  ServerOptions options;
  options.sessions = 1;
  ServerThread server(options);
  Peer first_agent(server.port(), Role::kAgent);
  ASSERT_TRUE(log.WaitFor(first_agent.address() + " joined"));
  Peer second_agent(server.port(), Role::kAgent);
  ASSERT_TRUE(log.WaitFor(second_agent.address() + " joined"));
  EXPECT_TRUE(log.Contains("session 2: agent " + second_agent.address() + " joined"));
  Peer env(server.port(), Role::kEnvironment);
  Peer experiment(server.port(), Role::kExperiment);
  // Session 1 starts; with --sessions 1 the forming session 2 can never run, so its agent is
  // sent kRLTerm, as rl_glue does to an agent it will not use.
  EXPECT_TRUE(second_agent.TermThenClose());
  experiment.Send(wire::RLInit{});
  ASSERT_TRUE(std::holds_alternative<wire::EnvInit>(env.Expect<wire::EnvRequest>()));
  env.Send(wire::EnvInitTaskSpec{"x"});
  EXPECT_TRUE(std::holds_alternative<wire::AgentInit>(first_agent.Expect<wire::AgentRequest>()));
}

// The first experiment keeps its session: a second anonymous one forms the next session, and the
// agent and environment that arrive after both join the first.
TEST_F(ServerSessionTest, SecondAnonymousExperimentWaitsForTheNextSessionInsteadOfReplacingTheFirst) {
  ServerThread server;
  Peer first(server.port(), Role::kExperiment);
  ASSERT_TRUE(log.WaitFor(first.address() + " joined"));
  Peer second(server.port(), Role::kExperiment);
  ASSERT_TRUE(log.WaitFor(second.address() + " joined"));
  EXPECT_TRUE(log.Contains("session 2: experiment " + second.address() + " joined")) << log.Dump();
  Peer agent(server.port(), Role::kAgent);
  Peer env(server.port(), Role::kEnvironment);
  ASSERT_TRUE(first.Send(wire::RLInit{}));
  ASSERT_TRUE(std::holds_alternative<wire::EnvInit>(env.Expect<wire::EnvRequest>()));
  env.Send(wire::EnvInitTaskSpec{"first's"});
  ASSERT_TRUE(std::holds_alternative<wire::AgentInit>(agent.Expect<wire::AgentRequest>()));
  agent.Send(wire::AgentInitDone{});
  EXPECT_EQ(std::get<wire::RLInitReply>(first.Expect<wire::ExperimentReply>()).task_spec, "first's");
}

TEST_F(ServerSessionTest, NamedSessionRejectsASecondAgentAndKeepsTheLiveOne) {
  ServerThread server;
  Peer agent(server.port(), Role::kAgent, "session=alpha");
  ASSERT_TRUE(log.WaitFor(agent.address() + " joined"));
  Peer intruder(server.port(), Role::kAgent, "session=alpha");
  EXPECT_TRUE(intruder.TermThenClose());
  EXPECT_TRUE(log.Contains(intruder.address(), "session 'alpha' already has an agent"));
  Peer env(server.port(), Role::kEnvironment, "session=alpha");
  Peer experiment(server.port(), Role::kExperiment, "session=alpha");
  experiment.Send(wire::RLAgentMessage{"who"});
  ASSERT_TRUE(std::holds_alternative<wire::AgentMessage>(agent.Expect<wire::AgentRequest>()));
}

TEST_F(ServerSessionTest, NamedSessionsFormIndependentlyOfArrivalOrder) {
  ServerThread server;
  Peer env_b(server.port(), Role::kEnvironment, "session=b");
  Peer agent_a(server.port(), Role::kAgent, "session=a");
  Peer env_a(server.port(), Role::kEnvironment, "session=a");
  Peer experiment_b(server.port(), Role::kExperiment, "session=b");
  Peer agent_b(server.port(), Role::kAgent, "session=b");
  Peer experiment_a(server.port(), Role::kExperiment, "session=a");
  experiment_a.Send(wire::RLEnvMessage{"to a"});
  experiment_b.Send(wire::RLEnvMessage{"to b"});
  EXPECT_EQ(std::get<wire::EnvMessage>(env_a.Expect<wire::EnvRequest>()).text, "to a");
  EXPECT_EQ(std::get<wire::EnvMessage>(env_b.Expect<wire::EnvRequest>()).text, "to b");
}

TEST_F(ServerSessionTest, AgentDisconnectMidEpisodeEndsOnlyItsSession) {
  ServerThread server;
  Trio a(server.port(), "a");
  Trio b(server.port(), "b");
  a.Init();
  b.Init();
  a.Start();
  b.Start();
  const std::string agent_address = a.agent.address();
  a.experiment.Send(wire::RLStep{});
  ASSERT_TRUE(std::holds_alternative<wire::EnvStep>(a.env.Expect<wire::EnvRequest>()));
  a.env.Send(wire::EnvStepResult{0, 0.0, Ints({1})});
  ASSERT_TRUE(std::holds_alternative<wire::AgentStep>(a.agent.Expect<wire::AgentRequest>()));
  a.agent.Close();
  EXPECT_TRUE(a.env.TermThenClose());
  EXPECT_TRUE(a.experiment.ClosedByServer());
  EXPECT_TRUE(log.Contains("session 1 'a': agent " + agent_address,
                           "closed its connection while kAgentStep (6) was outstanding",
                           "kRLTerm sent to the environment"));
  b.Step(1);
  b.Step(2);
}

TEST_F(ServerSessionTest, EnvironmentAnsweringWithTheWrongCodeEndsTheSession) {
  ServerThread server;
  Trio trio(server.port());
  trio.Init();
  trio.experiment.Send(wire::RLStep{});
  ASSERT_TRUE(std::holds_alternative<wire::EnvStep>(trio.env.Expect<wire::EnvRequest>()));
  trio.env.Send(wire::EnvCleanupDone{});
  trio.ExpectNormalEnd();
  EXPECT_TRUE(log.Contains("environment " + trio.env.address(), "answered kEnvStep (13) with kEnvCleanup (14)"));
}

TEST_F(ServerSessionTest, EnvironmentAnsweringWithAnUnknownCodeEndsTheSession) {
  ServerThread server;
  Trio trio(server.port());
  trio.Init();
  trio.experiment.Send(wire::RLStart{});
  ASSERT_TRUE(std::holds_alternative<wire::EnvStart>(trio.env.Expect<wire::EnvRequest>()));
  const std::uint8_t bogus[] = {0, 0, 0, 99, 0, 0, 0, 0};
  trio.env.SendBytes(bogus);
  trio.ExpectNormalEnd();
  EXPECT_TRUE(log.Contains("answered kEnvStart (12) with a frame the codec rejects", "99 (unknown)"));
}

TEST_F(ServerSessionTest, CountOverTheLimitEndsTheSession) {
  ServerThread server;
  Trio trio(server.port());
  trio.Init();
  trio.experiment.Send(wire::RLEnvStart{});
  ASSERT_TRUE(std::holds_alternative<wire::EnvStart>(trio.env.Expect<wire::EnvRequest>()));
  // kEnvStart reply claiming numInts = 1000001 (the reference exits on this).
  const std::uint8_t reply[] = {0, 0, 0, 12, 0, 0, 0, 12, 0, 0x0f, 0x42, 0x41, 0, 0, 0, 0, 0, 0, 0, 0};
  trio.env.SendBytes(reply);
  trio.ExpectNormalEnd();
  EXPECT_TRUE(log.Contains("environment " + trio.env.address(), "count over limit"));
}

TEST_F(ServerSessionTest, UnknownExperimentCodeEndsTheSessionAndTermsTheOthers) {
  ServerThread server;
  Trio trio(server.port());
  trio.Init();
  const std::uint8_t unknown[] = {0, 0, 0, 99, 0, 0, 0, 5, 1, 2, 3, 4, 5};
  trio.experiment.SendBytes(unknown);
  trio.ExpectNormalEnd();
  EXPECT_TRUE(log.Contains("experiment " + trio.experiment.address(), "99 (unknown)", "other sessions unaffected"));
}

TEST_F(ServerSessionTest, AgentClosingInsideAFrameIsReportedAsTruncated) {
  ServerThread server;
  Trio trio(server.port());
  trio.Init();
  trio.experiment.Send(wire::RLAgentStart{Ints({3})});
  ASSERT_TRUE(std::holds_alternative<wire::AgentStart>(trio.agent.Expect<wire::AgentRequest>()));
  const std::uint8_t header_and_part[] = {0, 0, 0, 5, 0, 0, 0, 16, 0, 0, 0, 1};
  trio.agent.SendBytes(header_and_part);
  const std::string agent_address = trio.agent.address();
  trio.agent.Close();
  EXPECT_TRUE(trio.env.TermThenClose());
  EXPECT_TRUE(trio.experiment.ClosedByServer());
  EXPECT_TRUE(log.Contains("agent " + agent_address, "closed its connection inside a frame"));
}

TEST_F(ServerSessionTest, ReplyTimeoutEndsTheSessionOfAStalledEnvironment) {
  ServerOptions options;
  options.reply_timeout = std::chrono::milliseconds(20);
  ServerThread server(options);
  Trio trio(server.port());
  // The very first request stalls, so no earlier reply has to beat the short deadline.
  trio.experiment.Send(wire::RLStart{});
  ASSERT_TRUE(std::holds_alternative<wire::EnvStart>(trio.env.Expect<wire::EnvRequest>()));
  // The environment never answers; it is still connected, so it is told to terminate too.
  EXPECT_TRUE(trio.env.TermThenClose());
  EXPECT_TRUE(trio.agent.TermThenClose());
  EXPECT_TRUE(trio.experiment.ClosedByServer());
  EXPECT_TRUE(log.Contains("environment " + trio.env.address(), "reply timeout",
                           "while kEnvStart (12) was outstanding"));
}

TEST_F(ServerSessionTest, IdleTimeoutEndsASessionWhoseExperimentGoesQuiet) {
  ServerOptions options;
  options.idle_timeout = std::chrono::milliseconds(20);
  ServerThread server(options);
  // The experiment's only request is already waiting when the session starts, so the idle
  // deadline first runs after its reply, when the experiment has gone quiet for good.
  Peer experiment(server.port(), Role::kExperiment);
  experiment.Send(wire::RLNumSteps{});
  Peer agent(server.port(), Role::kAgent);
  Peer env(server.port(), Role::kEnvironment);
  EXPECT_TRUE(std::holds_alternative<wire::RLNumStepsReply>(experiment.Expect<wire::ExperimentReply>()));
  EXPECT_TRUE(agent.TermThenClose());
  EXPECT_TRUE(env.TermThenClose());
  EXPECT_TRUE(experiment.ClosedByServer());
  EXPECT_TRUE(log.Contains("experiment " + experiment.address(), "idle timeout"));
}

TEST_F(ServerSessionTest, PeerLeavingAFormingSessionFreesItsPlace) {
  ServerThread server;
  {
    Peer early_agent(server.port(), Role::kAgent);
    ASSERT_TRUE(log.WaitFor(early_agent.address() + " joined"));
  }
  ASSERT_TRUE(log.WaitFor("closed its connection before the session started"));
  Trio trio(server.port());
  trio.Init();
}

// Its RL_init is read and held while the session forms; its close must still be seen.
TEST_F(ServerSessionTest, ExperimentLeavingAfterItsFirstRequestFreesItsPlace) {
  ServerThread server;
  {
    Peer early_experiment(server.port(), Role::kExperiment);
    ASSERT_TRUE(early_experiment.Send(wire::RLInit{}));
    ASSERT_TRUE(log.WaitFor(early_experiment.address() + " joined"));
  }
  ASSERT_TRUE(log.WaitFor("closed its connection before the session started"));
  Trio trio(server.port());
  trio.Init();
}

// Each port groups alone: an environment of port A and an agent of port B never form a session,
// whatever the order they arrive in.
TEST_F(ServerSessionTest, SessionsNeverMixPeersOfTwoPorts) {
  ServerOptions options;
  options.ports = {0, 0};
  options.threads = 2;
  ServerThread server(std::move(options));
  const auto ports = server.server().bound_ports();
  ASSERT_EQ(ports.size(), 2u);
  ASSERT_NE(ports[0], ports[1]);
  Peer env_a(ports[0], Role::kEnvironment);
  Peer agent_b(ports[1], Role::kAgent);
  Peer experiment_a(ports[0], Role::kExperiment);
  ASSERT_TRUE(experiment_a.Send(wire::RLInit{}));
  Peer env_b(ports[1], Role::kEnvironment);
  Peer experiment_b(ports[1], Role::kExperiment);
  Peer agent_a(ports[0], Role::kAgent);
  auto init = [](Peer& experiment, Peer& env, Peer& agent, const std::string& task_spec) {
    ASSERT_TRUE(std::holds_alternative<wire::EnvInit>(env.Expect<wire::EnvRequest>()));
    env.Send(wire::EnvInitTaskSpec{task_spec});
    ASSERT_TRUE(std::holds_alternative<wire::AgentInit>(agent.Expect<wire::AgentRequest>()));
    agent.Send(wire::AgentInitDone{});
    EXPECT_EQ(std::get<wire::RLInitReply>(experiment.Expect<wire::ExperimentReply>()).task_spec, task_spec);
  };
  init(experiment_a, env_a, agent_a, "port a");
  ASSERT_TRUE(experiment_b.Send(wire::RLInit{}));
  init(experiment_b, env_b, agent_b, "port b");
}

// Reading on while the session forms must not mean buffering without bound.
TEST_F(ServerSessionTest, FormingExperimentFloodingRequestsIsClosedAndItsPlaceFreed) {
  ServerThread server;
  Peer flooder(server.port(), Role::kExperiment);
  wire::Encoder encoder;
  std::vector<std::uint8_t> flood;
  for (int i = 0; i < 10'000; ++i) {
    const auto frame = encoder.Encode(wire::RLStep{});
    flood.insert(flood.end(), frame.begin(), frame.end());
  }
  flooder.SendBytes(flood);
  EXPECT_TRUE(flooder.ClosedByServer());
  ASSERT_TRUE(log.WaitFor("of further requests before its session started"));
  Trio trio(server.port());
  trio.Init();
}

TEST_F(ServerSessionTest, StopEndsEverySessionLikeANormalEnd) {
  auto server = std::make_unique<ServerThread>();
  Trio trio(server->port());
  trio.Init();
  Peer waiting_env(server->port(), Role::kEnvironment);  // forms a second session
  ASSERT_TRUE(log.WaitFor(waiting_env.address() + " joined"));
  server->server().Stop();
  trio.ExpectNormalEnd();
  EXPECT_TRUE(waiting_env.TermThenClose());
  EXPECT_TRUE(server->WaitUntilFinished());
}

TEST_F(ServerSessionTest, SessionsLimitReturnsFromRunAfterThatManySessions) {
  ServerOptions options;
  options.sessions = 2;
  ServerThread server(options);
  for (int i = 0; i < 2; ++i) {
    Trio trio(server.port());
    trio.Init();
    trio.experiment.Close();
    EXPECT_TRUE(trio.agent.TermThenClose());
    EXPECT_TRUE(trio.env.TermThenClose());
  }
  EXPECT_TRUE(server.WaitUntilFinished());
  EXPECT_EQ(server.server().sessions_ended(), 2);
  EXPECT_TRUE(log.Contains("session 2: ended after"));
}

TEST_F(ServerSessionTest, SummaryLineCountsStepsAndEpisodes) {
  ServerThread server;
  Trio trio(server.port());
  trio.Init();
  trio.Start();
  trio.Step(1);
  trio.Step(2);
  trio.experiment.Close();
  EXPECT_TRUE(trio.agent.TermThenClose());
  ASSERT_TRUE(log.WaitFor("session 1: ended after"));
  EXPECT_TRUE(log.Contains("session 1: ended after", "2 steps, 0 episodes", "step latency mean"));
}

TEST_F(ServerSessionTest, RecordWritesOneTranscriptPerConnectionAndOneForTheSession) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("rlbridge-record-" + std::to_string(::getpid()) + "-" +
                    ::testing::UnitTest::GetInstance()->current_test_info()->name());
  std::filesystem::remove_all(dir);
  ServerOptions options;
  options.record_dir = dir;
  {
    ServerThread server(options);
    Trio trio(server.port(), "rec");
    trio.Init("VERSION RL-Glue-3.0");
    trio.experiment.Close();
    EXPECT_TRUE(trio.agent.TermThenClose());
    EXPECT_TRUE(trio.env.TermThenClose());
  }
  auto read = [](const std::filesystem::path& path) {
    std::ifstream in(path);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
  };
  const std::string env_text = read(dir / "session-1-rec.conn1-environment.txt");
  EXPECT_NE(env_text.find("1\t"), std::string::npos);
  // Byte columns as in shared/interop/traces; the decoded column in the codec's notation (format.h).
  const std::string handshake = wire::ToString(wire::Connect{3, "session=rec"});
  EXPECT_NE(env_text.find("client->core\tenvironment\t3\tkEnvironmentConnection\t11\t73657373696f6e3d726563\t" +
                          handshake + "\n"),
            std::string::npos)
      << env_text;
  EXPECT_NE(env_text.find("core->client\tenvironment\t11\tkEnvInit\t0\t\t" + wire::ToString(wire::EnvRequest{wire::EnvInit{}}) + "\n"),
            std::string::npos)
      << env_text;
  EXPECT_NE(env_text.find("client->core\tenvironment\t11\tkEnvInit\t23\t00000013"), std::string::npos) << env_text;
  EXPECT_NE(env_text.find("\t" + wire::ToString(wire::EnvReply{wire::EnvInitTaskSpec{"VERSION RL-Glue-3.0"}}) + "\n"),
            std::string::npos)
      << env_text;
  EXPECT_NE(env_text.find("core->client\tenvironment\t35\tkRLTerm\t0"), std::string::npos) << env_text;
  const std::string session_text = read(dir / "session-1-rec.session.txt");
  EXPECT_NE(session_text.find("c3\t2\t"), std::string::npos) << session_text;  // the experiment's RL_init
  EXPECT_TRUE(std::filesystem::exists(dir / "session-1-rec.conn2-agent.txt"));
  EXPECT_TRUE(std::filesystem::exists(dir / "session-1-rec.conn3-experiment.txt"));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace rlbridge::net::testing
