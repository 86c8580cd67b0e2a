// The glue state machine against scripted typed peers: every experiment command, the counter
// and RL_episode rules of PROTOCOL.md §5-§6, and the faults it reports.
#include "codec/relay/relay.h"

#include <gtest/gtest.h>

#include <functional>
#include <string>
#include <tuple>
#include <vector>

namespace rlbridge::relay {
namespace {

using wire::AbstractType;

AbstractType Ints(std::vector<std::int32_t> ints) { return AbstractType{.ints = std::move(ints), .doubles = {}, .chars = {}}; }

// The deterministic environment of the all-commands trace: observation = steps since start,
// terminal with reward 1 at step `episode_length`, reward 0 before.
struct ScriptedEnv {
  int episode_length = 5;
  int position = 0;
  std::string task_spec = "VERSION RL-Glue-3.0";
  std::vector<wire::EnvRequest> received;

  wire::EnvReply Answer(const wire::EnvRequest& request) {
    received.push_back(request);
    if (std::holds_alternative<wire::EnvInit>(request)) return wire::EnvInitTaskSpec{task_spec};
    if (std::holds_alternative<wire::EnvStart>(request)) {
      position = 0;
      return wire::EnvStartObservation{Ints({0})};
    }
    if (std::holds_alternative<wire::EnvStep>(request)) {
      ++position;
      const bool terminal = position >= episode_length;
      return wire::EnvStepResult{terminal ? 1 : 0, terminal ? 1.0 : 0.0, Ints({position})};
    }
    if (std::holds_alternative<wire::EnvCleanup>(request)) return wire::EnvCleanupDone{};
    return wire::EnvMessageReply{"env:" + std::get<wire::EnvMessage>(request).text};
  }
};

// An agent whose n-th action (over the whole session) is ints=[100 + n], so a test can tell
// which action travelled where.
struct ScriptedAgent {
  int actions_given = 0;
  std::vector<wire::AgentRequest> received;

  wire::AgentReply Answer(const wire::AgentRequest& request) {
    received.push_back(request);
    if (std::holds_alternative<wire::AgentInit>(request)) return wire::AgentInitDone{};
    if (std::holds_alternative<wire::AgentStart>(request)) return wire::AgentStartAction{NextAction()};
    if (std::holds_alternative<wire::AgentStep>(request)) return wire::AgentStepAction{NextAction()};
    if (std::holds_alternative<wire::AgentEnd>(request)) return wire::AgentEndDone{};
    if (std::holds_alternative<wire::AgentCleanup>(request)) return wire::AgentCleanupDone{};
    return wire::AgentMessageReply{"agent:" + std::get<wire::AgentMessage>(request).text};
  }
  AbstractType NextAction() { return Ints({100 + ++actions_given}); }
  int count(std::size_t index) const {
    int n = 0;
    for (const auto& r : received) n += r.index() == index ? 1 : 0;
    return n;
  }
};

// Drives one experiment request through the relay and the scripted peers to its reply.
class RelayTest : public ::testing::Test {
 protected:
  wire::ExperimentReply Run(const wire::ExperimentRequest& request, bool* end_session = nullptr) {
    Action action = relay.OnExperimentRequest(request);
    for (int hops = 0; hops < 10000; ++hops) {
      if (auto* to_env = std::get_if<SendToEnv>(&action)) {
        action = relay.OnEnvReply(env.Answer(*to_env->request));
      } else if (auto* to_agent = std::get_if<SendToAgent>(&action)) {
        action = relay.OnAgentReply(agent.Answer(*to_agent->request));
      } else if (auto* reply = std::get_if<ReplyToExperiment>(&action)) {
        if (end_session) *end_session = reply->end_session;
        EXPECT_TRUE(relay.idle());
        return *reply->reply;
      } else {
        ADD_FAILURE() << "unexpected fault: " << std::get<Fault>(action).reason;
        return {};
      }
    }
    ADD_FAILURE() << "request did not finish";
    return {};
  }
  template <class ReplyType>
  ReplyType RunAs(const wire::ExperimentRequest& request) {
    auto reply = Run(request);
    EXPECT_TRUE(std::holds_alternative<ReplyType>(reply)) << "reply alternative " << reply.index();
    return std::holds_alternative<ReplyType>(reply) ? std::get<ReplyType>(reply) : ReplyType{};
  }
  std::int32_t NumSteps() { return RunAs<wire::RLNumStepsReply>(wire::RLNumSteps{}).num_steps; }
  std::int32_t NumEpisodes() { return RunAs<wire::RLNumEpisodesReply>(wire::RLNumEpisodes{}).num_episodes; }
  double Return() { return RunAs<wire::RLReturnReply>(wire::RLReturn{}).total_reward; }
  wire::RLStepReply Step() { return RunAs<wire::RLStepReply>(wire::RLStep{}); }
  const AbstractType& LastEnvStepAction() {
    for (auto it = env.received.rbegin(); it != env.received.rend(); ++it) {
      if (auto* step = std::get_if<wire::EnvStep>(&*it)) return step->action;
    }
    static const AbstractType none;
    ADD_FAILURE() << "no kEnvStep sent";
    return none;
  }

  Relay relay;
  ScriptedEnv env;
  ScriptedAgent agent;
};

constexpr std::size_t kAgentEndIndex = 3;  // position of AgentEnd in wire::AgentRequest

TEST_F(RelayTest, InitSendsEnvInitThenAgentInitWithTheTaskSpecAndRepliesWithIt) {
  auto reply = RunAs<wire::RLInitReply>(wire::RLInit{});
  EXPECT_EQ(reply.task_spec, env.task_spec);
  ASSERT_EQ(env.received.size(), 1u);
  EXPECT_TRUE(std::holds_alternative<wire::EnvInit>(env.received[0]));
  ASSERT_EQ(agent.received.size(), 1u);
  EXPECT_EQ(std::get<wire::AgentInit>(agent.received[0]).task_spec, env.task_spec);
}

TEST_F(RelayTest, RepeatedInitWithoutCleanupKeepsTaskSpecWhenEnvAnswersEmpty) {
  Run(wire::RLInit{});
  env.task_spec.clear();
  auto reply = RunAs<wire::RLInitReply>(wire::RLInit{});
  EXPECT_EQ(reply.task_spec, "VERSION RL-Glue-3.0");
  EXPECT_EQ(std::get<wire::AgentInit>(agent.received.back()).task_spec, "VERSION RL-Glue-3.0");
}

TEST_F(RelayTest, InitAfterCleanupGivesEmptyTaskSpecWhenEnvAnswersEmpty) {
  Run(wire::RLInit{});
  Run(wire::RLCleanup{});
  env.task_spec.clear();
  EXPECT_EQ(RunAs<wire::RLInitReply>(wire::RLInit{}).task_spec, "");
}

TEST_F(RelayTest, CleanupSendsEnvCleanupThenAgentCleanupEvenTwice) {
  Run(wire::RLCleanup{});
  Run(wire::RLCleanup{});
  EXPECT_EQ(env.received.size(), 2u);
  EXPECT_EQ(agent.received.size(), 2u);
  EXPECT_TRUE(std::holds_alternative<wire::EnvCleanup>(env.received[1]));
  EXPECT_TRUE(std::holds_alternative<wire::AgentCleanup>(agent.received[1]));
}

TEST_F(RelayTest, StartRepliesWithEnvObservationAndAgentActionAndCountsOneStep) {
  Run(wire::RLInit{});
  auto reply = RunAs<wire::RLStartReply>(wire::RLStart{});
  EXPECT_EQ(reply.observation, Ints({0}));
  EXPECT_EQ(reply.action, Ints({101}));
  EXPECT_EQ(std::get<wire::AgentStart>(agent.received.back()).observation, Ints({0}));
  EXPECT_EQ(NumSteps(), 1);
}

TEST_F(RelayTest, StepBeforeAnyStartSendsEmptyAction) {
  Run(wire::RLInit{});
  Step();
  EXPECT_EQ(LastEnvStepAction(), AbstractType{});
}

TEST_F(RelayTest, StepSendsTheAgentsLatestActionAndRepliesWithTheNextOne) {
  Run(wire::RLInit{});
  Run(wire::RLStart{});
  auto reply = Step();
  EXPECT_EQ(LastEnvStepAction(), Ints({101}));
  EXPECT_EQ(reply.terminal, 0);
  EXPECT_EQ(reply.observation, Ints({1}));
  EXPECT_EQ(reply.action, Ints({102}));
  auto& agent_step = std::get<wire::AgentStep>(agent.received.back());
  EXPECT_EQ(agent_step.observation, Ints({1}));
  EXPECT_EQ(agent_step.reward, 0.0);
}

TEST_F(RelayTest, TerminalStepCallsAgentEndAndRepliesWithTheActionJustGivenToTheEnv) {
  Run(wire::RLInit{});
  Run(wire::RLStart{});
  for (int i = 0; i < 4; ++i) Step();
  auto reply = Step();
  EXPECT_EQ(reply.terminal, 1);
  EXPECT_EQ(reply.reward, 1.0);
  EXPECT_EQ(reply.observation, Ints({5}));
  EXPECT_EQ(reply.action, LastEnvStepAction());
  EXPECT_EQ(reply.action, Ints({105}));
  EXPECT_EQ(std::get<wire::AgentEnd>(agent.received.back()).reward, 1.0);
}

TEST_F(RelayTest, TerminalStepBeforeAnyNonTerminalStepRepliesWithEmptyAction) {
  env.episode_length = 1;
  Run(wire::RLInit{});
  Run(wire::RLStart{});
  auto reply = Step();
  EXPECT_EQ(reply.terminal, 1);
  EXPECT_EQ(reply.action, AbstractType{});
}

TEST_F(RelayTest, CountersOfAFiveStepEpisode) {
  Run(wire::RLInit{});
  Run(wire::RLStart{});
  for (int i = 0; i < 5; ++i) Step();
  EXPECT_EQ(NumSteps(), 5);
  EXPECT_EQ(NumEpisodes(), 1);
  EXPECT_EQ(Return(), 1.0);
  EXPECT_EQ(relay.totals().env_steps, 5u);
  EXPECT_EQ(relay.totals().episodes, 1u);
}

TEST_F(RelayTest, InitResetsCountersButNotTheLastAction) {
  Run(wire::RLInit{});
  Run(wire::RLStart{});
  for (int i = 0; i < 5; ++i) Step();
  Run(wire::RLCleanup{});
  Run(wire::RLInit{});
  EXPECT_EQ(NumSteps(), 0);
  EXPECT_EQ(NumEpisodes(), 0);
  EXPECT_EQ(Return(), 0.0);
  Step();
  EXPECT_EQ(LastEnvStepAction(), Ints({105}));
}

// PROTOCOL.md §6, observed with a 5-step environment: limit -> (terminal, num_steps).
class RelayEpisodeLimitTest : public RelayTest,
                              public ::testing::WithParamInterface<std::tuple<std::uint32_t, int, int>> {};

TEST_P(RelayEpisodeLimitTest, EpisodeStepLimitGivesTheReferenceTerminalAndNumSteps) {
  const auto [limit, terminal, num_steps] = GetParam();
  Run(wire::RLInit{});
  auto reply = RunAs<wire::RLEpisodeReply>(wire::RLEpisode{limit});
  EXPECT_EQ(reply.terminal, terminal);
  EXPECT_EQ(NumSteps(), num_steps);
  EXPECT_EQ(NumEpisodes(), terminal);
  EXPECT_EQ(agent.count(kAgentEndIndex), terminal) << "agent_end only on a natural end";
  const int env_steps = terminal ? 5 : num_steps - 1;
  EXPECT_EQ(env.received.size(), 2u + static_cast<unsigned>(env_steps));  // init, start, steps
}

INSTANTIATE_TEST_SUITE_P(ReferenceTable, RelayEpisodeLimitTest,
                         ::testing::Values(std::tuple{0u, 1, 5}, std::tuple{1u, 0, 1}, std::tuple{2u, 0, 2},
                                           std::tuple{4u, 0, 4}, std::tuple{5u, 0, 5}, std::tuple{6u, 1, 5},
                                           std::tuple{7u, 1, 5}));

TEST_F(RelayTest, EpisodeStepsUseEachNewAgentAction) {
  Run(wire::RLInit{});
  Run(wire::RLEpisode{0});
  std::vector<AbstractType> sent;
  for (const auto& r : env.received) {
    if (auto* step = std::get_if<wire::EnvStep>(&r)) sent.push_back(step->action);
  }
  EXPECT_EQ(sent, (std::vector{Ints({101}), Ints({102}), Ints({103}), Ints({104}), Ints({105})}));
}

TEST_F(RelayTest, TerminalOtherThanOneIsForwardedButDoesNotEndTheEpisodeCount) {
  Run(wire::RLInit{});
  Run(wire::RLStart{});
  // Answer the next env step by hand with terminal = 2.
  Action action = relay.OnExperimentRequest(wire::RLStep{});
  ASSERT_TRUE(std::holds_alternative<SendToEnv>(action));
  action = relay.OnEnvReply(wire::EnvStepResult{2, 0.5, Ints({9})});
  ASSERT_TRUE(std::holds_alternative<SendToAgent>(action));
  EXPECT_TRUE(std::holds_alternative<wire::AgentStep>(*std::get<SendToAgent>(action).request));
  action = relay.OnAgentReply(wire::AgentStepAction{Ints({7})});
  auto& reply = std::get<wire::RLStepReply>(*std::get<ReplyToExperiment>(action).reply);
  EXPECT_EQ(reply.terminal, 2);
  EXPECT_EQ(reply.action, Ints({7}));
  EXPECT_EQ(NumSteps(), 2);
  EXPECT_EQ(NumEpisodes(), 0);
}

TEST_F(RelayTest, EpisodeStopsOnANonZeroTerminalAndReturnsItAsSent) {
  Run(wire::RLInit{});
  Action action = relay.OnExperimentRequest(wire::RLEpisode{0});
  action = relay.OnEnvReply(wire::EnvStartObservation{Ints({0})});
  action = relay.OnAgentReply(wire::AgentStartAction{Ints({1})});
  ASSERT_TRUE(std::holds_alternative<SendToEnv>(action));
  action = relay.OnEnvReply(wire::EnvStepResult{2, 0.0, Ints({1})});
  ASSERT_TRUE(std::holds_alternative<SendToAgent>(action));
  action = relay.OnAgentReply(wire::AgentStepAction{Ints({1})});
  auto& reply = std::get<wire::RLEpisodeReply>(*std::get<ReplyToExperiment>(action).reply);
  EXPECT_EQ(reply.terminal, 2);
}

TEST_F(RelayTest, MessagesAreForwardedUpToTheFirstNulBothWays) {
  auto to_agent = RunAs<wire::RLAgentMessageReply>(wire::RLAgentMessage{std::string("hi\0there", 8)});
  EXPECT_EQ(std::get<wire::AgentMessage>(agent.received.back()).text, "hi");
  EXPECT_EQ(to_agent.text, "agent:hi");
  auto to_env = RunAs<wire::RLEnvMessageReply>(wire::RLEnvMessage{""});
  EXPECT_EQ(std::get<wire::EnvMessage>(env.received.back()).text, "");
  EXPECT_EQ(to_env.text, "env:");
}

TEST_F(RelayTest, ReplyStringFromThePeerIsCutAtItsFirstNul) {
  Action action = relay.OnExperimentRequest(wire::RLEnvMessage{"q"});
  action = relay.OnEnvReply(wire::EnvMessageReply{std::string("ok\0junk", 7)});
  EXPECT_EQ(std::get<wire::RLEnvMessageReply>(*std::get<ReplyToExperiment>(action).reply).text, "ok");
}

TEST_F(RelayTest, TermRepliesAndAsksToEndTheSessionWithoutTouchingThePeers) {
  bool end_session = false;
  auto reply = Run(wire::RLTerm{"ignored"}, &end_session);
  EXPECT_TRUE(std::holds_alternative<wire::RLTermReply>(reply));
  EXPECT_TRUE(end_session);
  EXPECT_TRUE(env.received.empty());
  EXPECT_TRUE(agent.received.empty());
}

TEST_F(RelayTest, OrdinaryRepliesDoNotEndTheSession) {
  bool end_session = true;
  Run(wire::RLNumSteps{}, &end_session);
  EXPECT_FALSE(end_session);
}

TEST_F(RelayTest, ExperimentalEnvStartAndEnvStepKeepTheCounters) {
  auto start = RunAs<wire::RLEnvStartReply>(wire::RLEnvStart{});
  EXPECT_EQ(start.observation, Ints({0}));
  auto step = RunAs<wire::RLEnvStepReply>(wire::RLEnvStep{Ints({42})});
  EXPECT_EQ(LastEnvStepAction(), Ints({42}));
  EXPECT_EQ(step.observation, Ints({1}));
  EXPECT_EQ(NumSteps(), 2);
  EXPECT_TRUE(agent.received.empty());
  for (int i = 0; i < 4; ++i) Run(wire::RLEnvStep{Ints({0})});
  EXPECT_EQ(NumSteps(), 5);
  EXPECT_EQ(NumEpisodes(), 1);
  EXPECT_EQ(Return(), 1.0);
}

// PROTOCOL.md §5: RL_env_start sets total_reward = 0 and num_steps = 1, as RL_start does, so a
// return earned before it is not carried into the next episode.
TEST_F(RelayTest, ExperimentalEnvStartResetsTheReturnAndTheStepCount) {
  Run(wire::RLInit{});
  Run(wire::RLStart{});
  for (int i = 0; i < 5; ++i) Step();
  ASSERT_EQ(Return(), 1.0);
  RunAs<wire::RLEnvStartReply>(wire::RLEnvStart{});
  EXPECT_EQ(Return(), 0.0);
  EXPECT_EQ(NumSteps(), 1);
  for (int i = 0; i < 5; ++i) Run(wire::RLEnvStep{Ints({0})});
  EXPECT_EQ(Return(), 1.0);
}

TEST_F(RelayTest, ExperimentalAgentCallsForwardWithoutCounting) {
  auto start = RunAs<wire::RLAgentStartReply>(wire::RLAgentStart{Ints({7})});
  EXPECT_EQ(start.action, Ints({101}));
  EXPECT_EQ(std::get<wire::AgentStart>(agent.received.back()).observation, Ints({7}));
  auto step = RunAs<wire::RLAgentStepReply>(wire::RLAgentStep{0.5, Ints({8})});
  EXPECT_EQ(step.action, Ints({102}));
  EXPECT_EQ(std::get<wire::AgentStep>(agent.received.back()).reward, 0.5);
  RunAs<wire::RLAgentEndReply>(wire::RLAgentEnd{1.5});
  EXPECT_EQ(std::get<wire::AgentEnd>(agent.received.back()).reward, 1.5);
  EXPECT_EQ(NumSteps(), 0);
  EXPECT_TRUE(env.received.empty());
}

TEST_F(RelayTest, ExperimentalAgentStepChangesTheActionTheNextStepSends) {
  Run(wire::RLInit{});
  Run(wire::RLStart{});                               // action 101
  Run(wire::RLAgentStep{0.0, Ints({3})});             // action 102 overwrites the agent buffer
  Step();
  EXPECT_EQ(LastEnvStepAction(), Ints({102}));
}

TEST_F(RelayTest, ExperimentalAgentStartDoesNotArmTheStepActionBeforeStart) {
  Run(wire::RLInit{});
  Run(wire::RLAgentStart{Ints({0})});
  Step();
  EXPECT_EQ(LastEnvStepAction(), AbstractType{});
}

TEST_F(RelayTest, EnvReplyWithTheWrongCodeIsAFaultOfTheEnvironment) {
  Action action = relay.OnExperimentRequest(wire::RLStep{});
  ASSERT_TRUE(std::holds_alternative<SendToEnv>(action));
  action = relay.OnEnvReply(wire::EnvCleanupDone{});
  auto* fault = std::get_if<Fault>(&action);
  ASSERT_NE(fault, nullptr);
  EXPECT_EQ(fault->peer, wire::Role::kEnvironment);
  EXPECT_EQ(fault->reason, "answered kEnvStep (13) with kEnvCleanup (14)");
}

TEST_F(RelayTest, AgentReplyNobodyAskedForIsAFaultOfTheAgent) {
  Action action = relay.OnAgentReply(wire::AgentStepAction{});
  auto* fault = std::get_if<Fault>(&action);
  ASSERT_NE(fault, nullptr);
  EXPECT_EQ(fault->peer, wire::Role::kAgent);
  EXPECT_EQ(fault->reason, "sent kAgentStep (6) while no request was outstanding");
}

TEST_F(RelayTest, AgentTermReplyWhileAStepIsOutstandingIsAFault) {
  relay.OnExperimentRequest(wire::RLAgentStep{0.0, {}});
  Action action = relay.OnAgentReply(wire::TermDone{});
  ASSERT_TRUE(std::holds_alternative<Fault>(action));
  EXPECT_EQ(std::get<Fault>(action).reason, "answered kAgentStep (6) with kRLTerm (35)");
}

TEST_F(RelayTest, SecondRequestBeforeTheFirstIsAnsweredIsAFaultOfTheExperiment) {
  relay.OnExperimentRequest(wire::RLInit{});
  EXPECT_FALSE(relay.idle());
  EXPECT_EQ(relay.awaited_from_env(), wire::Code::kEnvInit);
  Action action = relay.OnExperimentRequest(wire::RLStep{});
  ASSERT_TRUE(std::holds_alternative<Fault>(action));
  EXPECT_EQ(std::get<Fault>(action).peer, wire::Role::kExperiment);
}

TEST_F(RelayTest, OutstandingReplyIsTrackedPerPeer) {
  relay.OnExperimentRequest(wire::RLInit{});
  EXPECT_EQ(relay.awaited_from_env(), wire::Code::kEnvInit);
  EXPECT_FALSE(relay.awaited_from_agent());
  relay.OnEnvReply(wire::EnvInitTaskSpec{"x"});
  EXPECT_FALSE(relay.awaited_from_env());
  EXPECT_EQ(relay.awaited_from_agent(), wire::Code::kAgentInit);
}

}  // namespace
}  // namespace rlbridge::relay
