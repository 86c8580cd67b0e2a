// The served agent driven in-process with the messages a core sends (the socket loop itself is
// codec/client's; serve_socket_test.cc runs it for real).
#include "proxies/serve_agent.h"

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "proxies/control_messages.h"
#include "proxies/description_taskspec.h"

namespace rlbridge::proxies {
namespace {

constexpr const char* kChainSpec =
    "VERSION RL-Glue-3.0 PROBLEMTYPE episodic DISCOUNTFACTOR 0.9 OBSERVATIONS INTS (0 9) ACTIONS INTS (0 1) "
    "REWARDS (-1 0) EXTRA";
constexpr const char* kContinuousSpec =
    "VERSION RL-Glue-3.0 PROBLEMTYPE episodic DISCOUNTFACTOR 1 OBSERVATIONS DOUBLES (2 -1 1) ACTIONS DOUBLES "
    "(-2 2) REWARDS (-1 1) EXTRA";

// Logs every call, and acts with state + 100 when learning, state + 200 when not.
class RecordingAgent final : public Agent<int, int> {
 public:
  explicit RecordingAgent(std::vector<std::string>& log) : log_(log) {}
  void ExperimentStarted(const EnvironmentDescription<int, int>& d) override {
    log_.push_back("ExperimentStarted " + std::to_string(d.state.Dimensionality()) + " state dims");
  }
  void EpisodeStarted(const State<int>& s) override { log_.push_back("EpisodeStarted " + Text(s)); }
  const Action<int>& GetActionWhenLearning(const State<int>& s) override {
    action_.SetSingleValue(s.SingleValue() + 100);
    log_.push_back("Learning " + Text(s));
    return action_;
  }
  void Learn(const Sample<int, int>& sample) override {
    log_.push_back("Learn " + Text(sample.previous_state) + " a" + std::to_string(sample.action.SingleValue()) + " -> " +
                   Text(sample.current_state) + " r" + std::to_string(static_cast<int>(sample.reward)));
  }
  void EpisodeEnded() override { log_.push_back("EpisodeEnded"); }
  void ExperimentEnded() override { log_.push_back("ExperimentEnded"); }
  const Action<int>& GetActionWhenNotLearning(const State<int>& s) override {
    action_.SetSingleValue(s.SingleValue() + 200);
    log_.push_back("NotLearning " + Text(s));
    return action_;
  }

 private:
  static std::string Text(const State<int>& s) {
    return s.IsTerminal() ? "terminal" : std::to_string(s.SingleValue());
  }
  std::vector<std::string>& log_;
  Action<int> action_{0};
};

wire::AbstractType Ints(std::vector<std::int32_t> ints) { return {std::move(ints), {}, {}}; }

std::vector<std::int32_t> IntsOf(const wire::AbstractTypeView& view) { return {view.ints.begin(), view.ints.end()}; }

class ServedRecordingAgent : public ::testing::Test {
 protected:
  std::vector<std::string> log;
  ServedAgent<int, int> served{std::make_unique<RecordingAgent>(log), "recorder", 0};
};

TEST_F(ServedRecordingAgent, EpisodeBecomesTheNativeCallsInOrder) {
  served.AgentInit(kChainSpec);
  EXPECT_EQ(IntsOf(served.AgentStart(Ints({3}))), std::vector<std::int32_t>{103});
  EXPECT_EQ(IntsOf(served.AgentStep(-1, Ints({4}))), std::vector<std::int32_t>{104});
  served.AgentEnd(0);
  served.AgentCleanup();
  EXPECT_EQ(log, (std::vector<std::string>{"ExperimentStarted 1 state dims", "EpisodeStarted 3", "Learning 3",
                                           "Learn 3 a103 -> 4 r-1", "Learning 4", "Learn 4 a104 -> terminal r0",
                                           "EpisodeEnded", "ExperimentEnded"}));
}

TEST_F(ServedRecordingAgent, EpisodeCutByAStepLimitEndsAtTheNextStart) {
  served.AgentInit(kChainSpec);
  served.AgentStart(Ints({3}));
  served.AgentStep(-1, Ints({4}));
  log.clear();
  served.AgentStart(Ints({0}));  // RL_episode cut the last one: no agent_end came
  EXPECT_EQ(log, (std::vector<std::string>{"EpisodeEnded", "EpisodeStarted 0", "Learning 0"}));
}

TEST_F(ServedRecordingAgent, FrozenPresentationLeavesTheLearningEpisodeToResumeExactly) {
  served.AgentInit(kChainSpec);
  served.AgentStart(Ints({3}));
  served.AgentStep(-1, Ints({4}));  // the learning episode is at state 4, action 104
  EXPECT_EQ(served.AgentMessage("rlbridge/1 freeze-learning"), "rlbridge/1 ok");
  log.clear();
  EXPECT_EQ(IntsOf(served.AgentStart(Ints({7}))), std::vector<std::int32_t>{207});
  EXPECT_EQ(IntsOf(served.AgentStep(-1, Ints({8}))), std::vector<std::int32_t>{208});
  served.AgentEnd(0);
  EXPECT_EQ(log, (std::vector<std::string>{"NotLearning 7", "NotLearning 8"}));

  EXPECT_EQ(served.AgentMessage("rlbridge/1 unfreeze-learning"), "rlbridge/1 ok");
  log.clear();
  served.AgentStep(-1, Ints({5}));
  EXPECT_EQ(log, (std::vector<std::string>{"Learn 4 a104 -> 5 r-1", "Learning 5"}));
}

TEST_F(ServedRecordingAgent, AnAgentThatNeedsNoBoundsStartsOnANonTaskSpec3) {
  served.AgentInit("sample task spec");
  EXPECT_EQ(log.front(), "ExperimentStarted 0 state dims");
  EXPECT_EQ(IntsOf(served.AgentStart(Ints({3}))), std::vector<std::int32_t>{103});
}

TEST_F(ServedRecordingAgent, ObservationOfTheWrongTypeIsRefusedNamingBoth) {
  served.AgentInit(kChainSpec);
  try {
    served.AgentStart(wire::AbstractType{{}, {0.5}, {}});
    FAIL() << "accepted a double observation";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("0 ints, 1 double and 0 chars; it needs 1 int"), std::string::npos)
        << error.what();
  }
}

TEST_F(ServedRecordingAgent, CharsInAnObservationAreIgnored) {
  served.AgentInit(kChainSpec);
  EXPECT_EQ(IntsOf(served.AgentStart(wire::AbstractType{{3}, {}, "xyz"})), std::vector<std::int32_t>{103});
}

TEST_F(ServedRecordingAgent, OtherMessagesGetTheStockEmptyAnswer) {
  EXPECT_EQ(served.AgentMessage("what is your name?"), "");
  EXPECT_EQ(served.AgentMessage("rlbridge/1 hello"), "rlbridge/1 ok freeze-learning unfreeze-learning seed");
  EXPECT_TRUE(served.AgentMessage("rlbridge/1 jump").starts_with("rlbridge/1 error unknown command 'jump'"));
}

TEST(AgentServer, IntAgentGivenADoublesTaskSpecRefusesSayingWhatItGotAndNeeds) {
  AgentServer server({.name = "q-learning"});
  try {
    server.AgentInit(kContinuousSpec);
    FAIL() << "q-learning accepted double observations";
  } catch (const TaskSpecMismatch& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("q-learning needs (int state, int action)"), std::string::npos) << message;
    EXPECT_NE(message.find("2 double observations and 1 double action"), std::string::npos) << message;
  }
}

TEST(AgentServer, AgentThatNeedsBoundsRefusesANonTaskSpec3WithBothReasons) {
  AgentServer server({.name = "q-learning"});
  try {
    server.AgentInit("sample task spec");
    FAIL() << "q-learning started without bounds";
  } catch (const TaskSpecMismatch& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("q-learning cannot start: the task spec 'sample task spec' is not a Task Spec 3.0"),
              std::string::npos)
        << message;
    EXPECT_NE(message.find("one state and one action dimension"), std::string::npos) << message;
  }
}

TEST(AgentServer, BuildsTheAgentForTheProblemTypeTheTaskSpecDescribes) {
  AgentServer server({.name = "random"});
  server.AgentInit(kContinuousSpec);
  ASSERT_TRUE(server.problem_type().has_value());
  EXPECT_EQ(*server.problem_type(), (ProblemTypeOf<double, double>()));
  const wire::AbstractTypeView action = server.AgentStart(wire::AbstractType{{}, {0.1, 0.2}, {}});
  ASSERT_EQ(action.doubles.size(), 1u);
  EXPECT_TRUE(action.ints.empty());
  EXPECT_GE(action.doubles[0], -2);
  EXPECT_LE(action.doubles[0], 2);
}

TEST(AgentServer, NameThatExistsForSeveralTypesNeedsProblemTypeWhenTheSpecCannotTell) {
  AgentServer server({.name = "random"});
  EXPECT_THROW(server.AgentInit("sample task spec"), TaskSpecMismatch);
}

TEST(AgentServer, UnknownNamesAndParametersFailBeforeAnyConnection) {
  EXPECT_THROW(AgentServer({.name = "q-lerning"}), std::invalid_argument);
  EXPECT_THROW(AgentServer({.name = "q-learning", .parameters = {{"epsilonn", "0.1"}}}), std::invalid_argument);
  EXPECT_THROW(AgentServer({.name = "q-learning", .parameters = {{"epsilon", "2"}}}), std::invalid_argument);
  EXPECT_THROW(AgentServer({.name = "q-learning", .problem_type = ProblemTypeOf<double, double>()}),
               std::invalid_argument);
}

// Eight actions of a random agent over the chain spec.
std::vector<std::int32_t> RandomActions(AgentServer& server) {
  server.AgentInit(kChainSpec);
  std::vector<std::int32_t> actions;
  actions.push_back(server.AgentStart(Ints({0})).ints[0]);
  for (int i = 0; i < 7; ++i) actions.push_back(server.AgentStep(-1, Ints({0})).ints[0]);
  return actions;
}

TEST(AgentServer, SeedMessageBeforeInitGivesTheSameStreamAsTheSeedOption) {
  AgentServer seeded_by_option({.name = "random", .seed = 99});
  AgentServer seeded_by_message({.name = "random", .seed = 5});
  EXPECT_EQ(seeded_by_message.AgentMessage("rlbridge/1 seed 99"), "rlbridge/1 ok");
  AgentServer other_seed({.name = "random", .seed = 5});
  const auto expected = RandomActions(seeded_by_option);
  EXPECT_EQ(RandomActions(seeded_by_message), expected);
  EXPECT_NE(RandomActions(other_seed), expected);
}

TEST(AgentServer, FreezeBeforeInitHoldsForTheAgentBuiltLater) {
  AgentServer server({.name = "q-learning"});
  EXPECT_EQ(server.AgentMessage("rlbridge/1 freeze-learning"), "rlbridge/1 ok");
  server.AgentInit(kChainSpec);
  // Frozen q-learning acts greedily (all Q = 0: action 0) and an end without a start is ignored.
  EXPECT_EQ(server.AgentStart(Ints({2})).ints[0], 0);
  EXPECT_NO_THROW(server.AgentEnd(0));
}

}  // namespace
}  // namespace rlbridge::proxies
