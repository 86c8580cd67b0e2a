// Several sessions through one `rlbridge core` at once must each produce exactly what they
// produce alone: no reply crosses sessions, no session waits on another's episode.
#include <gtest/gtest.h>

#include <fstream>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "codec/client/agent_client.h"
#include "codec/client/environment_client.h"
#include "codec/client/experiment.h"
#include "tests/net/support/client_session.h"
#include "tests/net/support/core_process.h"
#include "tests/net/support/raw_connection.h"

namespace rlbridge::testing {
namespace {

// Distinct salts and shapes, so a reply delivered to the wrong session changes the results.
std::vector<SessionPlan> DistinctPlans(int count, bool named) {
  std::vector<SessionPlan> plans;
  for (int i = 0; i < count; ++i) {
    plans.push_back({.session = named ? "s" + std::to_string(i) : "",
                     .shape = {.observation_ints = 5 + i, .observation_doubles = 5, .episode_length = 6 + 3 * i, .salt = 100 * i},
                     .episodes = 4,
                     .pause_at_step = 0});
  }
  return plans;
}

std::vector<SessionResults> SoloRuns(std::uint16_t port, const std::vector<SessionPlan>& plans) {
  std::vector<SessionResults> results;
  for (const SessionPlan& plan : plans) results.push_back(RunSession(port, plan));
  return results;
}

void ExpectConcurrentRunsMatchSolo(std::uint16_t port, const std::vector<SessionPlan>& plans) {
  const std::vector<SessionResults> solo = SoloRuns(port, plans);
  std::vector<std::unique_ptr<ClientSession>> sessions;
  for (const SessionPlan& plan : plans) sessions.push_back(std::make_unique<ClientSession>(port, plan));
  for (std::size_t i = 0; i < plans.size(); ++i) {
    const SessionResults together = sessions[i]->Wait();
    EXPECT_EQ(sessions[i]->error(), "") << "session " << i;
    EXPECT_EQ(together, solo[i]) << "session " << i << " together: " << Describe(together) << "\nalone: " << Describe(solo[i]);
  }
}

TEST(CoreSessions, FourConcurrentNamedSessionsEachMatchTheirSoloRun) {
  CoreProcess core;
  ExpectConcurrentRunsMatchSolo(core.port(), DistinctPlans(4, /*named=*/true));
  EXPECT_TRUE(core.Running());
}

TEST(CoreSessions, UnnamedSessionsGroupedByArrivalEachMatchTheirSoloRun) {
  CoreProcess core;
  ExpectConcurrentRunsMatchSolo(core.port(), DistinctPlans(3, /*named=*/false));
  EXPECT_TRUE(core.Running());
}

TEST(CoreSessions, LargeObservationSessionDoesNotDisturbSmallOnes) {
  CoreProcess core;
  std::vector<SessionPlan> plans = DistinctPlans(3, /*named=*/true);
  plans[0].shape.observation_ints = 50'000;
  plans[0].shape.observation_doubles = 50'000;
  ExpectConcurrentRunsMatchSolo(core.port(), plans);
}

// One thread alternates RL_step between sessions, so their requests interleave step by step.
struct SteppedSession {
  explicit SteppedSession(std::uint16_t port, const SessionPlan& plan)
      : environment(plan.shape), options(TestConnectionOptions(port, plan.session)), experiment(options) {
    env_thread = std::thread([this] { Guard(env_error, [&] { client::RunEnvironment(environment, options); }); });
    agent_thread = std::thread([this] { Guard(agent_error, [&] { client::RunAgent(agent, options); }); });
  }
  ~SteppedSession() {
    experiment.Close();
    env_thread.join();
    agent_thread.join();
  }
  template <class F>
  static void Guard(std::string& error, F f) {
    try {
      f();
    } catch (const std::exception& e) {
      error = e.what();
    }
  }
  // One RL_step (an RL_start first, and after every terminal); appends what it saw to `log`.
  void Advance() {
    if (!in_episode) {
      const client::StartResult start = experiment.Start();
      log.push_back(start.observation.ints.at(0));
      in_episode = true;
      return;
    }
    const client::StepResult step = experiment.Step();
    log.push_back(step.observation.ints.at(0));
    log.push_back(static_cast<std::int64_t>(step.reward * 2));
    log.push_back(step.action.ints.at(0));
    if (step.terminal == 1) {
      log.push_back(experiment.NumSteps());
      in_episode = false;
    }
  }

  CountingEnvironment environment;
  ParityAgent agent;
  client::ConnectionOptions options;
  client::Experiment experiment;
  std::thread env_thread, agent_thread;
  std::string env_error, agent_error;
  std::vector<std::int64_t> log;
  bool in_episode = false;
};

std::vector<std::int64_t> StepAlone(std::uint16_t port, const SessionPlan& plan, int advances) {
  SteppedSession session(port, plan);
  session.experiment.Init();
  for (int i = 0; i < advances; ++i) session.Advance();
  return session.log;
}

TEST(CoreSessions, InterleavedStepsAcrossSessionsMatchEachSessionAlone) {
  CoreProcess core;
  const std::vector<SessionPlan> plans = DistinctPlans(3, /*named=*/true);
  constexpr int kAdvances = 60;
  std::vector<std::vector<std::int64_t>> alone;
  for (const SessionPlan& plan : plans) alone.push_back(StepAlone(core.port(), plan, kAdvances));

  std::vector<std::unique_ptr<SteppedSession>> sessions;
  for (const SessionPlan& plan : plans) sessions.push_back(std::make_unique<SteppedSession>(core.port(), plan));
  for (auto& session : sessions) session->experiment.Init();
  for (int i = 0; i < kAdvances; ++i) {
    for (auto& session : sessions) session->Advance();
  }
  for (std::size_t i = 0; i < sessions.size(); ++i) EXPECT_EQ(sessions[i]->log, alone[i]) << "session " << i;
  sessions.clear();  // closes the experiments: every agent and environment thread must end cleanly
}

// Twelve unmodified experiments at once, as reference programs run them: anonymous peers, each
// experiment with its own port (RLGLUE_PORT), all started at the same moment from their own
// threads, so arrivals on different ports interleave freely.
void ExpectOnePortEachForADozenAnonymousExperiments(const std::vector<std::string>& core_arguments) {
  constexpr int kExperiments = 12;
  CoreProcess core(core_arguments, kExperiments);
  ASSERT_EQ(core.ports().size(), static_cast<std::size_t>(kExperiments));
  std::vector<SessionPlan> plans = DistinctPlans(kExperiments, /*named=*/false);
  for (int i = 0; i < kExperiments; i += 3) {
    plans[i].shape.observation_doubles = 0;  // three kinds: ints only, ints and doubles, big
    plans[i + 2].shape.observation_ints = 2'000;
  }
  std::vector<SessionResults> solo;
  for (int i = 0; i < kExperiments; ++i) solo.push_back(RunSession(core.ports()[i], plans[i]));

  std::vector<std::unique_ptr<ClientSession>> sessions(kExperiments);
  std::vector<std::thread> starters;
  for (int i = 0; i < kExperiments; ++i) {
    starters.emplace_back([&, i] { sessions[i] = std::make_unique<ClientSession>(core.ports()[i], plans[i]); });
  }
  for (std::thread& starter : starters) starter.join();
  for (int i = 0; i < kExperiments; ++i) {
    const SessionResults together = sessions[i]->Wait();
    EXPECT_EQ(sessions[i]->error(), "") << "experiment " << i;
    EXPECT_EQ(together, solo[i]) << "experiment " << i << " together: " << Describe(together)
                                 << "\nalone: " << Describe(solo[i]);
  }
  EXPECT_TRUE(core.Running());
}

TEST(CoreSessions, ADozenAnonymousExperimentsOnePortEachAllPass) { ExpectOnePortEachForADozenAnonymousExperiments({}); }

TEST(CoreSessions, ADozenAnonymousExperimentsOnFourThreadsAllPass) {
  ExpectOnePortEachForADozenAnonymousExperiments({"--threads", "4"});
}

TEST(CoreSessions, SessionLimitCountsPerPort) {
  CoreProcess core({"--sessions", "1"}, 2);
  const std::vector<SessionPlan> plans = DistinctPlans(2, /*named=*/false);
  RunSession(core.ports()[0], plans[0]);
  ASSERT_TRUE(core.Running()) << "the core exited before its second port had served its session";
  RunSession(core.ports()[1], plans[1]);
  const std::optional<int> status = core.process().WaitForExit(kEventDeadline);
  ASSERT_TRUE(status.has_value()) << "the core was still running after one session on each port";
  EXPECT_EQ(DescribeWaitStatus(*status), "exited with status 0");
}

// With --allow 127.0.0.1/32 a client from 127.0.0.2 is closed before it is read: its agent
// handshake joins nothing, so the anonymous 127.0.0.1 triple after it forms its session alone.
TEST(CoreSessions, SourceOutsideTheAllowListIsRefusedAndNeverReachesASession) {
  CoreProcess core({"--allow", "127.0.0.1/32"});
  const SessionPlan plan = DistinctPlans(1, /*named=*/false)[0];
  const SessionResults solo = RunSession(core.port(), plan);
  RawConnection outsider(core.port(), "127.0.0.2");
  outsider.Send(Frame(wire::ToInt(wire::Code::kAgentConnection)));
  std::vector<Bytes> frames;
  EXPECT_TRUE(outsider.WaitForClose(&frames)) << "the core kept a connection from 127.0.0.2 open";
  EXPECT_TRUE(frames.empty());
  SessionResults results;
  ASSERT_NO_THROW(results = RunSession(core.port(), plan));
  EXPECT_EQ(results, solo) << Describe(results);
  EXPECT_TRUE(core.Running());
}

// On a dual-stack socket ("::") an IPv4 client's source arrives as ::ffff:127.0.0.1; an --allow
// network written either way must judge it as the IPv4 address it is.
TEST(CoreSessions, DualStackListenerAdmitsAMappedIpv4SourceByItsIpv4Network) {
  if (std::ifstream("/proc/sys/net/ipv6/bindv6only").get() != '0')
    GTEST_SKIP() << "net.ipv6.bindv6only is not 0 here: a socket on :: does not accept IPv4, so no source is mapped";
  const SessionPlan plan = DistinctPlans(1, /*named=*/false)[0];
  for (const std::string network : {"127.0.0.1/32", "::ffff:127.0.0.1"}) {
    std::unique_ptr<CoreProcess> core;
    try {
      core = std::make_unique<CoreProcess>(std::vector<std::string>{"--host", "::", "--allow", network});
    } catch (const std::runtime_error& error) {
      GTEST_SKIP() << "this machine cannot listen on :: (no IPv6?): " << error.what();
    }
    SessionResults results;
    EXPECT_NO_THROW(results = RunSession(core->port(), plan)) << "--allow " << network << " refused 127.0.0.1 on ::";
    EXPECT_EQ(results, RunSession(core->port(), plan)) << "--allow " << network;
    RawConnection outsider(core->port(), "127.0.0.2");
    outsider.Send(Frame(wire::ToInt(wire::Code::kAgentConnection)));
    std::vector<Bytes> frames;
    EXPECT_TRUE(outsider.WaitForClose(&frames)) << "--allow " << network << " admitted ::ffff:127.0.0.2";
    EXPECT_TRUE(core->Running());
  }
}

TEST(CoreSessions, ListeningBeyondLoopbackWithoutAllowIsAUsageError) {
  ChildProcess core({RlbridgeBinary(), "core", "--host", "0.0.0.0", "--port", "0"});
  const std::optional<int> status = core.WaitForExit(kEventDeadline);
  ASSERT_TRUE(status.has_value()) << "the core started listening on 0.0.0.0 without --allow";
  EXPECT_EQ(DescribeWaitStatus(*status), "exited with status 2");
}

TEST(CoreSessions, CoreWithASessionLimitExitsCleanlyAfterIt) {
  CoreProcess core({"--sessions", "2"});
  const std::vector<SessionPlan> plans = DistinctPlans(2, /*named=*/true);
  RunSession(core.port(), plans[0]);
  RunSession(core.port(), plans[1]);
  const std::optional<int> status = core.process().WaitForExit(kEventDeadline);
  ASSERT_TRUE(status.has_value()) << "the core was still running after its 2 sessions";
  EXPECT_EQ(DescribeWaitStatus(*status), "exited with status 0");
}

}  // namespace
}  // namespace rlbridge::testing
