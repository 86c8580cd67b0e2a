// Faults in one session of `rlbridge core`, each while a second, healthy session is paused in
// the middle of an episode. After every fault: the core is still up, the faulty session's
// surviving peers got kRLTerm and then a clean close (the experiment connection just closes),
// the healthy session finishes with exactly the results of a solo run, and a fresh session works.
#include <gtest/gtest.h>

#include <csignal>
#include <memory>
#include <string>
#include <vector>

#include "tests/net/support/client_session.h"
#include "tests/net/support/core_process.h"
#include "tests/net/support/scripted_peer.h"
#include "tests/net/support/trace_replay.h"

namespace rlbridge::testing {
namespace {

using End = PeerOutcome::End;

SessionPlan HealthyPlan(const std::string& name) {
  return {.session = name, .shape = {.observation_ints = 5, .observation_doubles = 5, .episode_length = 7, .salt = 11},
          .episodes = 3, .pause_at_step = 3};
}

const char* TestPeerBinary() { return RLBRIDGE_TEST_PEER; }

class CoreFault : public ::testing::Test {
 protected:
  virtual std::vector<std::string> CoreArguments() const { return {}; }

  void SetUp() override {
    core_ = std::make_unique<CoreProcess>(CoreArguments());
    SessionPlan solo = HealthyPlan("solo");
    solo.pause_at_step = 0;
    solo_ = RunSession(port(), solo);
    healthy_ = std::make_unique<ClientSession>(port(), HealthyPlan("healthy"));
    ASSERT_TRUE(healthy_->WaitUntilPaused()) << "the healthy session did not reach mid-episode: " << healthy_->error();
  }

  // The three checks every fault ends with.
  void ExpectCoreAndHealthySessionUnaffected() {
    ASSERT_TRUE(core_->Running()) << "the core died of the fault";
    const SessionResults healthy = healthy_->Wait();
    EXPECT_EQ(healthy_->error(), "");
    EXPECT_EQ(healthy, solo_) << "healthy: " << Describe(healthy) << "\nsolo:    " << Describe(solo_);
    SessionPlan fresh = HealthyPlan("fresh-after-fault");
    fresh.pause_at_step = 0;
    SessionResults after;
    ASSERT_NO_THROW(after = RunSession(port(), fresh));
    EXPECT_EQ(after, solo_) << "fresh: " << Describe(after);
    EXPECT_TRUE(core_->Running());
  }

  std::uint16_t port() const { return core_->port(); }

  std::unique_ptr<CoreProcess> core_;
  SessionResults solo_;
  std::unique_ptr<ClientSession> healthy_;
};

PeerScript Env(const std::string& session, Misbehaviour m = Misbehaviour::kNone, int at = 0) {
  return {.role = wire::Role::kEnvironment, .session = session, .episode_length = 0, .misbehaviour = m,
          .misbehave_at_step = at};
}
PeerScript Agent(const std::string& session, Misbehaviour m = Misbehaviour::kNone, int at = 0) {
  return {.role = wire::Role::kAgent, .session = session, .episode_length = 0, .misbehaviour = m,
          .misbehave_at_step = at};
}

// RL_init, RL_start and `steps` RL_steps, each answered with its own code.
void DriveIntoEpisode(RawExperiment& experiment, int steps) {
  ReadResult reply = experiment.Call(wire::Code::kRLInit);
  ASSERT_EQ(reply.code(), wire::ToInt(wire::Code::kRLInit)) << reply.Describe();
  reply = experiment.Call(wire::Code::kRLStart);
  ASSERT_EQ(reply.code(), wire::ToInt(wire::Code::kRLStart)) << reply.Describe();
  for (int i = 0; i < steps; ++i) {
    reply = experiment.Call(wire::Code::kRLStep);
    ASSERT_EQ(reply.code(), wire::ToInt(wire::Code::kRLStep)) << "step " << i + 1 << ": " << reply.Describe();
  }
}

// The core ends the experiment connection without a reply to the request that met the fault.
void ExpectExperimentClosedWithoutReply(RawExperiment& experiment) {
  std::vector<Bytes> frames;
  EXPECT_TRUE(experiment.connection().WaitForClose(&frames)) << "the experiment connection stayed open";
  EXPECT_TRUE(frames.empty()) << frames.size() << " frames before the close, first: " << Hex(frames.front());
}

void ExpectCleanTerm(ScriptedPeer& peer, const char* who) {
  const PeerOutcome outcome = peer.Finish();
  EXPECT_EQ(outcome.end, End::kTermThenClose) << who << ": " << Describe(outcome);
}

// The misbehaving peer itself: the core must close it (a kRLTerm first is allowed).
void ExpectClosedByCore(ScriptedPeer& peer, const char* who) {
  const PeerOutcome outcome = peer.Finish();
  EXPECT_TRUE(outcome.misbehaved) << who << ": " << Describe(outcome);
  EXPECT_TRUE(outcome.end == End::kTermThenClose || outcome.end == End::kClosedWithoutTerm || outcome.end == End::kClosedByUs)
      << who << ": " << Describe(outcome);
}

// A fault in the environment's reply to its third step, seen from the other two.
void RunEnvironmentFault(std::uint16_t port, Misbehaviour misbehaviour) {
  ScriptedPeer environment(port, Env("faulty", misbehaviour, 3));
  ScriptedPeer agent(port, Agent("faulty"));
  RawExperiment experiment(port, "faulty");
  DriveIntoEpisode(experiment, 2);
  experiment.connection().Send(Frame(wire::ToInt(wire::Code::kRLStep)));
  ExpectExperimentClosedWithoutReply(experiment);
  ExpectCleanTerm(agent, "agent");
  ExpectClosedByCore(environment, "environment");
}

void RunAgentFault(std::uint16_t port, Misbehaviour misbehaviour) {
  ScriptedPeer environment(port, Env("faulty"));
  ScriptedPeer agent(port, Agent("faulty", misbehaviour, 3));
  RawExperiment experiment(port, "faulty");
  DriveIntoEpisode(experiment, 2);
  experiment.connection().Send(Frame(wire::ToInt(wire::Code::kRLStep)));
  ExpectExperimentClosedWithoutReply(experiment);
  ExpectCleanTerm(environment, "environment");
  ExpectClosedByCore(agent, "agent");
}

// A fault on the experiment connection after two steps: agent and env are told and closed.
template <class Fault>
void RunExperimentFault(std::uint16_t port, Fault fault) {
  ScriptedPeer environment(port, Env("faulty"));
  ScriptedPeer agent(port, Agent("faulty"));
  RawExperiment experiment(port, "faulty");
  DriveIntoEpisode(experiment, 2);
  fault(experiment);
  ExpectCleanTerm(environment, "environment");
  ExpectCleanTerm(agent, "agent");
}

TEST_F(CoreFault, UnknownCodeFromExperimentEndsOnlyItsSession) {
  RunExperimentFault(port(), [](RawExperiment& experiment) {
    const std::uint8_t payload[] = {1, 2, 3, 4, 5};  // err-unknown-code-from-exp: code 99, 5 bytes
    experiment.connection().Send(Frame(99, payload));
    ExpectExperimentClosedWithoutReply(experiment);
  });
  ExpectCoreAndHealthySessionUnaffected();
}

TEST_F(CoreFault, EnvironmentReplyWithWrongCodeEndsOnlyItsSession) {
  RunEnvironmentFault(port(), Misbehaviour::kReplyWithUnknownCode);
  ExpectCoreAndHealthySessionUnaffected();
}

TEST_F(CoreFault, EnvironmentCountOverOneMillionEndsOnlyItsSession) {
  RunEnvironmentFault(port(), Misbehaviour::kReplyWithCountOverLimit);
  ExpectCoreAndHealthySessionUnaffected();
}

TEST_F(CoreFault, EnvironmentDisconnectMidEpisodeEndsOnlyItsSession) {
  RunEnvironmentFault(port(), Misbehaviour::kCloseInsteadOfReply);
  ExpectCoreAndHealthySessionUnaffected();
}

TEST_F(CoreFault, AgentDisconnectMidEpisodeEndsOnlyItsSession) {
  RunAgentFault(port(), Misbehaviour::kCloseInsteadOfReply);
  ExpectCoreAndHealthySessionUnaffected();
}

TEST_F(CoreFault, ExperimentClosingMidEpisodeTermsAgentAndEnvironment) {
  RunExperimentFault(port(), [](RawExperiment& experiment) { experiment.connection().Close(); });
  ExpectCoreAndHealthySessionUnaffected();
}

TEST_F(CoreFault, ExperimentHalfCloseMidEpisodeTermsAgentAndEnvironment) {
  RunExperimentFault(port(), [](RawExperiment& experiment) {
    experiment.connection().ShutdownWrite();
    ExpectExperimentClosedWithoutReply(experiment);
  });
  ExpectCoreAndHealthySessionUnaffected();
}

TEST_F(CoreFault, AgentHalfCloseMidEpisodeEndsOnlyItsSession) {
  RunAgentFault(port(), Misbehaviour::kShutdownWriteInsteadOfReply);
  ExpectCoreAndHealthySessionUnaffected();
}

TEST_F(CoreFault, EnvironmentFrameCutAfterItsHeaderEndsOnlyItsSession) {
  RunEnvironmentFault(port(), Misbehaviour::kHeaderThenClose);
  ExpectCoreAndHealthySessionUnaffected();
}

TEST_F(CoreFault, ExperimentFrameCutAfterItsHeaderTermsAgentAndEnvironment) {
  RunExperimentFault(port(), [](RawExperiment& experiment) {
    experiment.connection().Send(HeaderOnly(wire::ToInt(wire::Code::kRLEpisode), 4));
    experiment.connection().ShutdownWrite();
    ExpectExperimentClosedWithoutReply(experiment);
  });
  ExpectCoreAndHealthySessionUnaffected();
}

TEST_F(CoreFault, EnvironmentLengthOf4GiBIsRejectedFromTheHeader) {
  RunEnvironmentFault(port(), Misbehaviour::kOversizedLength);
  ExpectCoreAndHealthySessionUnaffected();
}

TEST_F(CoreFault, ExperimentLengthOf4GiBIsRejectedFromTheHeader) {
  RunExperimentFault(port(), [](RawExperiment& experiment) {
    experiment.connection().Send(HeaderOnly(wire::ToInt(wire::Code::kRLAgentMessage), 0xFFFFFFFFu));
    ExpectExperimentClosedWithoutReply(experiment);  // the socket stays open on our side
  });
  ExpectCoreAndHealthySessionUnaffected();
}

// err-silent-connect-and-unknown-conn-type, unnamed as recorded: the reference took the silent
// connection for a second agent and later died of SIGPIPE; neither may join a session here.
TEST_F(CoreFault, SilentAndUnknownTypeConnectionsJoinNoSession) {
  ScriptedPeer agent(port(), Agent(""));
  RawConnection(port()).Close();  // connects and closes without a handshake
  ScriptedPeer environment(port(), Env(""));
  RawConnection unknown(port());
  unknown.Send(Frame(7));
  RawExperiment experiment(port(), "");
  DriveIntoEpisode(experiment, 3);
  experiment.connection().Close();
  ExpectCleanTerm(agent, "agent");
  ExpectCleanTerm(environment, "environment");
  EXPECT_TRUE(unknown.WaitForClose()) << "a connection of type 7 was left open";
  ExpectCoreAndHealthySessionUnaffected();
}

// The same scenario played as its programs ran, whatever our core answers: the agent gives up
// (FIN) before the others come, the experiment sends RL_init right after its handshake, then
// experiment and environment go away. Their places must be free at once, so the next anonymous
// triple forms its own session instead of joining the dead experiment's.
TEST_F(CoreFault, SilentConnectScenarioLeavesNoPlaceTakenForTheNextAnonymousTriple) {
  const TracesLocation traces = Traces();
  if (!traces.present) GTEST_SKIP() << "reference traces not found at " << traces.path;
  const wire::Transcript scenario = LoadSessionTranscript(traces.path, "err-silent-connect-and-unknown-conn-type");
  ASSERT_TRUE(scenario.ok()) << scenario.error;
  auto played = PlayClientSide(port(), scenario);
  SessionPlan next = HealthyPlan("");
  next.pause_at_step = 0;
  SessionResults after;
  ASSERT_NO_THROW(after = RunSession(port(), next));
  EXPECT_EQ(after, solo_) << "the triple after the scenario: " << Describe(after);
  ExpectCoreAndHealthySessionUnaffected();
}

// An experiment stopped (Ctrl-C, kill) after its RL_init, before any agent or environment came.
TEST_F(CoreFault, ExperimentKilledAfterItsInitFreesItsPlaceForTheNextAnonymousTriple) {
  ChildProcess experiment({TestPeerBinary(), "experiment-init", std::to_string(port()), ""});
  ASSERT_TRUE(experiment.WaitForLineStartingWith("sent RL_init", kEventDeadline)) << "the experiment sent nothing";
  experiment.Signal(SIGKILL);
  ASSERT_TRUE(experiment.WaitForExit(kEventDeadline));
  SessionPlan next = HealthyPlan("");
  next.pause_at_step = 0;
  SessionResults after;
  ASSERT_NO_THROW(after = RunSession(port(), next));
  EXPECT_EQ(after, solo_) << "the triple after the killed experiment: " << Describe(after);
  ExpectCoreAndHealthySessionUnaffected();
}

// err-duplicate-agent-connection within one named session: one agent slot, so exactly one of the
// two agents serves the session and the other is turned away before any request. The reference
// replaced the first agent; a multi-session core may instead refuse the second (the live peer is
// never displaced). Which one wins depends on handshake order and is not asserted.
TEST_F(CoreFault, DuplicateAgentInOneSessionLeavesExactlyOneServing) {
  ScriptedPeer environment(port(), Env("dup"));
  ScriptedPeer first(port(), Agent("dup"));
  ScriptedPeer second(port(), Agent("dup"));
  RawExperiment experiment(port(), "dup");
  DriveIntoEpisode(experiment, 3);
  experiment.connection().Close();
  const PeerOutcome a = first.Finish(), b = second.Finish();
  const PeerOutcome& served = a.step_requests > 0 ? a : b;
  const PeerOutcome& replaced = a.step_requests > 0 ? b : a;
  EXPECT_EQ(served.step_requests, 3) << Describe(served);
  EXPECT_EQ(served.end, End::kTermThenClose) << Describe(served);
  EXPECT_EQ(replaced.step_requests, 0) << Describe(replaced);
  // The surplus agent is turned away (kRLTerm and close, or a bare close), never served.
  EXPECT_TRUE(replaced.end == End::kTermThenClose || replaced.end == End::kClosedWithoutTerm) << Describe(replaced);
  ExpectCleanTerm(environment, "environment");
  ExpectCoreAndHealthySessionUnaffected();
}

TEST_F(CoreFault, KilledEnvironmentProcessEndsOnlyItsSession) {
  ChildProcess environment({TestPeerBinary(), "environment", std::to_string(port()), "faulty"});
  ScriptedPeer agent(port(), Agent("faulty"));
  RawExperiment experiment(port(), "faulty");
  DriveIntoEpisode(experiment, 3);
  environment.Signal(SIGKILL);
  ASSERT_TRUE(environment.WaitForExit(kEventDeadline));
  experiment.connection().Send(Frame(wire::ToInt(wire::Code::kRLStep)));
  ExpectExperimentClosedWithoutReply(experiment);
  ExpectCleanTerm(agent, "agent");
  ExpectCoreAndHealthySessionUnaffected();
}

TEST_F(CoreFault, KilledAgentProcessEndsOnlyItsSession) {
  ScriptedPeer environment(port(), Env("faulty"));
  ChildProcess agent({TestPeerBinary(), "agent", std::to_string(port()), "faulty"});
  RawExperiment experiment(port(), "faulty");
  DriveIntoEpisode(experiment, 3);
  agent.Signal(SIGKILL);
  ASSERT_TRUE(agent.WaitForExit(kEventDeadline));
  experiment.connection().Send(Frame(wire::ToInt(wire::Code::kRLStep)));
  ExpectExperimentClosedWithoutReply(experiment);
  ExpectCleanTerm(environment, "environment");
  ExpectCoreAndHealthySessionUnaffected();
}

TEST_F(CoreFault, KilledExperimentProcessTermsAgentAndEnvironment) {
  ScriptedPeer environment(port(), Env("faulty"));
  ScriptedPeer agent(port(), Agent("faulty"));
  ChildProcess experiment({TestPeerBinary(), "experiment", std::to_string(port()), "faulty"});
  ASSERT_TRUE(experiment.WaitForLineStartingWith("mid-episode", kEventDeadline)) << "the experiment never stepped";
  experiment.Signal(SIGKILL);
  ASSERT_TRUE(experiment.WaitForExit(kEventDeadline));
  ExpectCleanTerm(environment, "environment");
  ExpectCleanTerm(agent, "agent");
  ExpectCoreAndHealthySessionUnaffected();
}

// Connections that never send a handshake must not hold up anyone else.
TEST_F(CoreFault, FloodOfSilentConnectionsDelaysNoSession) {
  std::vector<RawConnection> silent;
  for (int i = 0; i < 200; ++i) silent.emplace_back(port());
  ExpectCoreAndHealthySessionUnaffected();
  for (RawConnection& connection : silent) connection.Close();
  EXPECT_TRUE(core_->Running());
}

// A peer that stops answering, with a reply deadline set on the core.
class CoreFaultWithReplyTimeout : public CoreFault {
 protected:
  // --reply-timeout is in seconds.
  std::vector<std::string> CoreArguments() const override { return {"--reply-timeout", "0.3"}; }
};

TEST_F(CoreFaultWithReplyTimeout, StalledEnvironmentIsCutOffAtTheDeadline) {
  RunEnvironmentFault(port(), Misbehaviour::kStall);
  ExpectCoreAndHealthySessionUnaffected();
}

TEST_F(CoreFaultWithReplyTimeout, StalledAgentIsCutOffAtTheDeadline) {
  RunAgentFault(port(), Misbehaviour::kStall);
  ExpectCoreAndHealthySessionUnaffected();
}

}  // namespace
}  // namespace rlbridge::testing
