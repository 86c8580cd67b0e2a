// The served environment driven in-process with the messages a core sends.
#include "proxies/serve_environment.h"

#include <gtest/gtest.h>

#include <string>
#include <variant>
#include <vector>

#include "proxies/description_taskspec.h"

namespace rlbridge::proxies {
namespace {

std::unique_ptr<ServedEnvironmentHandler> PhdGrid(std::uint64_t seed = 0) {
  return MakeServedEnvironment({.name = "grid", .parameters = {{"grid_type", "cichosz-phd"}}, .seed = seed});
}

wire::AbstractType Action(std::int32_t a) { return {{a}, {}, {}}; }

TEST(ServedEnvironment, EnvInitAnswersTheDescriptionAsATaskSpecThatMapsBack) {
  auto grid = PhdGrid();
  const std::string text = grid->EnvInit();
  const auto parsed = taskspec::Parse(text);
  ASSERT_TRUE(std::holds_alternative<taskspec::TaskSpec>(parsed)) << text;
  std::optional<std::string> extra;
  const auto d = DescriptionFromTaskSpec<int, int>(std::get<taskspec::TaskSpec>(parsed), "test", &extra);
  EXPECT_EQ(d.state.dimensions.at(0).min, 0);
  EXPECT_EQ(d.action.dimensions.at(0).max, 3);
  EXPECT_EQ(d.discount, 0.95);
  EXPECT_EQ(extra, "rlbridge grid");
}

TEST(ServedEnvironment, StartAndStepsAnswerIntObservationsRewardAndTerminal) {
  auto grid = PhdGrid();
  grid->EnvInit();
  const wire::AbstractTypeView start = grid->EnvStart();
  ASSERT_EQ(start.ints.size(), 1u);
  EXPECT_TRUE(start.doubles.empty());
  EXPECT_TRUE(start.chars.empty());
  const client::EnvStepOutcome step = grid->EnvStep(Action(0));
  EXPECT_EQ(step.terminal, 0);
  EXPECT_EQ(step.reward, -1);
  ASSERT_EQ(step.observation.ints.size(), 1u);
}

TEST(ServedEnvironment, TheGoalEndsTheEpisodeWithTerminalOneAndRewardZero) {
  auto grid = PhdGrid();
  grid->EnvInit();
  grid->EnvStart();
  // A random walk (a fixed LCG, so the test is deterministic) reaches the goal of a finite map.
  std::uint32_t lcg = 12345;
  for (int step = 0; step < 100000; ++step) {
    lcg = lcg * 1664525u + 1013904223u;
    const client::EnvStepOutcome outcome = grid->EnvStep(Action(static_cast<std::int32_t>(lcg >> 30)));
    if (outcome.terminal == 1) {
      EXPECT_EQ(outcome.reward, 0);
      return;
    }
    ASSERT_EQ(outcome.terminal, 0);
    ASSERT_EQ(outcome.reward, -1);
  }
  FAIL() << "no terminal within 100000 steps";
}

TEST(ServedEnvironment, ActionOfTheWrongShapeIsRefusedNamingBoth) {
  auto grid = PhdGrid();
  grid->EnvInit();
  grid->EnvStart();
  try {
    grid->EnvStep(wire::AbstractType{{}, {1.0}, {}});
    FAIL() << "accepted a double action";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("grid: kEnvStep action has 0 ints, 1 double and 0 chars; it needs 1 int"),
              std::string::npos)
        << error.what();
  }
}

TEST(ServedEnvironment, HelloAnswersSeedOnlyAndFreezeIsRefused) {
  auto grid = PhdGrid();
  EXPECT_EQ(grid->EnvMessage("rlbridge/1 hello"), "rlbridge/1 ok seed");
  EXPECT_TRUE(grid->EnvMessage("rlbridge/1 freeze-learning").starts_with("rlbridge/1 error freeze-learning is for agents"));
  EXPECT_EQ(grid->EnvMessage("rlbridge/1 seed 4"), "rlbridge/1 ok");
  EXPECT_EQ(grid->EnvMessage("anything else"), "");
}

// The simple map draws a random start: the stream decides it.
std::vector<std::int32_t> SimpleStarts(ServedEnvironmentHandler& grid) {
  grid.EnvInit();
  std::vector<std::int32_t> starts;
  for (int i = 0; i < 6; ++i) starts.push_back(grid.EnvStart().ints[0]);
  return starts;
}

TEST(ServedEnvironment, SeedMessageRebindsTheStreamLikeTheSeedOption) {
  auto by_option = MakeServedEnvironment({.name = "grid", .seed = 31});
  auto by_message = MakeServedEnvironment({.name = "grid", .seed = 1});
  ASSERT_EQ(by_message->EnvMessage("rlbridge/1 seed 31"), "rlbridge/1 ok");
  auto other = MakeServedEnvironment({.name = "grid", .seed = 1});
  const auto expected = SimpleStarts(*by_option);
  EXPECT_EQ(SimpleStarts(*by_message), expected);
  EXPECT_NE(SimpleStarts(*other), expected);
}

TEST(ServedEnvironment, UnknownNameOrProblemTypeFailsWithTheChoices) {
  EXPECT_THROW(MakeServedEnvironment({.name = "gird"}), std::invalid_argument);
  try {
    MakeServedEnvironment({.name = "grid", .problem_type = ProblemTypeOf<double, double>()});
    FAIL();
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("it exists for (int state, int action)"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace rlbridge::proxies
