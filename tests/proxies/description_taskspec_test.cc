#include "proxies/description_taskspec.h"

#include <gtest/gtest.h>

#include <limits>
#include <string>
#include <variant>

namespace rlbridge::proxies {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

template <class T>
void ExpectSameSpace(const SpaceDescription<T>& expected, const SpaceDescription<T>& actual, const char* what) {
  ASSERT_EQ(expected.Dimensionality(), actual.Dimensionality()) << what;
  for (std::size_t i = 0; i < expected.Dimensionality(); ++i) {
    EXPECT_EQ(expected.dimensions[i].min, actual.dimensions[i].min) << what << " " << i << " min";
    EXPECT_EQ(expected.dimensions[i].max, actual.dimensions[i].max) << what << " " << i << " max";
    EXPECT_EQ(expected.dimensions[i].average, actual.dimensions[i].average) << what << " " << i << " average";
    EXPECT_EQ(expected.dimensions[i].standard_deviation, actual.dimensions[i].standard_deviation)
        << what << " " << i << " std";
  }
}

template <class S, class A>
void ExpectSameDescription(const EnvironmentDescription<S, A>& expected, const EnvironmentDescription<S, A>& actual) {
  ExpectSameSpace(expected.state, actual.state, "state");
  ExpectSameSpace(expected.action, actual.action, "action");
  EXPECT_EQ(expected.reward.min, actual.reward.min);
  EXPECT_EQ(expected.reward.max, actual.reward.max);
  EXPECT_EQ(expected.reward.average, actual.reward.average);
  EXPECT_EQ(expected.reward.standard_deviation, actual.reward.standard_deviation);
  EXPECT_EQ(expected.discount, actual.discount);
}

// Through the text, as over the wire: Emit, then Parse, then map back.
template <class S, class A>
EnvironmentDescription<S, A> ThroughText(const EnvironmentDescription<S, A>& description,
                                         std::optional<std::string>* other_extra = nullptr) {
  const std::string text = EmitTaskSpec(description, other_extra ? *other_extra : std::nullopt);
  const taskspec::ParseResult parsed = taskspec::Parse(text);
  const auto* spec = std::get_if<taskspec::TaskSpec>(&parsed);
  if (!spec) ADD_FAILURE() << "emitted text does not parse: " << text;
  return spec ? DescriptionFromTaskSpec<S, A>(*spec, "test", other_extra) : EnvironmentDescription<S, A>{};
}

EnvironmentDescription<int, int> GridLike() {
  EnvironmentDescription<int, int> d;
  d.state.dimensions = {{.min = 0, .max = 87}};
  d.action.dimensions = {{.min = 0, .max = 3}};
  d.reward = {.min = -1.0, .max = 10.0};
  d.discount = 0.95;
  return d;
}

TEST(DescriptionTaskSpec, BoundedDiscreteDescriptionEmitsThePlainSpecDotRLWrote) {
  // COMPONENTS.md §6.4 Grid (Simple), in the canonical emitter's spelling and with EXTRA.
  EXPECT_EQ(EmitTaskSpec(GridLike()),
            "VERSION RL-Glue-3.0 PROBLEMTYPE episodic DISCOUNTFACTOR 0.95 OBSERVATIONS INTS (0 87) ACTIONS INTS (0 3) "
            "REWARDS (-1 10) EXTRA");
  ExpectSameDescription(GridLike(), ThroughText(GridLike()));
}

TEST(DescriptionTaskSpec, UnknownBoundsBecomeUnspecAndComeBackUnknown) {
  EnvironmentDescription<double, double> d;
  d.state.dimensions = {{.min = std::nullopt, .max = 2.5}, {.min = -1.0, .max = std::nullopt}, {}};
  d.action.dimensions = {{.min = -1.0, .max = 1.0}};
  d.reward = {};
  d.discount = 1;
  const std::string text = EmitTaskSpec(d);
  EXPECT_NE(text.find("OBSERVATIONS DOUBLES (UNSPEC 2.5) (-1 UNSPEC) (UNSPEC UNSPEC) ACTIONS"), std::string::npos)
      << text;
  EXPECT_NE(text.find("REWARDS (UNSPEC UNSPEC)"), std::string::npos) << text;
  ExpectSameDescription(d, ThroughText(d));
}

TEST(DescriptionTaskSpec, InfiniteDoubleBoundsAreNegInfAndPosInf) {
  EnvironmentDescription<double, int> d;
  d.state.dimensions = {{.min = -kInf, .max = kInf}};
  d.action.dimensions = {{.min = 0, .max = 2}};
  d.reward = {.min = -kInf, .max = 0.0};
  const std::string text = EmitTaskSpec(d);
  EXPECT_NE(text.find("DOUBLES (NEGINF POSINF)"), std::string::npos) << text;
  EXPECT_NE(text.find("REWARDS (NEGINF 0)"), std::string::npos) << text;
  ExpectSameDescription(d, ThroughText(d));
}

TEST(DescriptionTaskSpec, IntNegInfAndPosInfReadAsUnknownBounds) {
  const auto parsed = taskspec::Parse(
      "VERSION RL-Glue-3.0 PROBLEMTYPE episodic DISCOUNTFACTOR 1 OBSERVATIONS INTS (NEGINF POSINF) ACTIONS INTS (0 1) "
      "REWARDS (-1 1) EXTRA");
  const auto d = DescriptionFromTaskSpec<int, int>(std::get<taskspec::TaskSpec>(parsed), "test");
  ASSERT_EQ(d.state.Dimensionality(), 1u);
  EXPECT_FALSE(d.state.dimensions[0].min.has_value());
  EXPECT_FALSE(d.state.dimensions[0].max.has_value());
}

TEST(DescriptionTaskSpec, ConsecutiveEqualRangesShareARepeatCount) {
  EnvironmentDescription<int, int> d;
  d.state.dimensions = {{.min = 0, .max = 1}, {.min = 0, .max = 1}, {.min = 0, .max = 1}, {.min = 2, .max = 5}};
  d.action.dimensions = {{.min = 0, .max = 4}};
  d.reward = {.min = 0.0, .max = 1.0};
  EXPECT_NE(EmitTaskSpec(d).find("INTS (3 0 1) (2 5) ACTIONS"), std::string::npos) << EmitTaskSpec(d);
  ExpectSameDescription(d, ThroughText(d));
}

TEST(DescriptionTaskSpec, AverageAndStandardDeviationTravelInTheExtraWord) {
  EnvironmentDescription<double, int> d;
  d.state.dimensions = {{.min = -1.2, .max = 0.5, .average = -0.3, .standard_deviation = 0.5},
                        {.min = -0.07, .max = 0.07, .average = 0.0, .standard_deviation = 0.04}};
  d.action.dimensions = {{.min = 0, .max = 2}};
  d.reward = {.min = -1.0, .max = 0.0, .average = -1.0, .standard_deviation = 0.1};
  d.discount = 0.99;
  const std::string text = EmitTaskSpec(d);
  EXPECT_TRUE(text.ends_with(" EXTRA rlbridge:stats=-0.3,0.5;0,0.04|?,?|-1,0.1")) << text;
  ExpectSameDescription(d, ThroughText(d));
}

TEST(DescriptionTaskSpec, PartlyKnownStatsKeepWhatIsUnknown) {
  EnvironmentDescription<double, double> d;
  d.state.dimensions = {{.min = 0.0, .max = 1.0, .average = 0.5}, {.standard_deviation = 2.0}};
  d.action.dimensions = {{.min = -1.0, .max = 1.0}};
  const std::string text = EmitTaskSpec(d);
  EXPECT_NE(text.find("rlbridge:stats=0.5,?;?,2|?,?|?,?"), std::string::npos) << text;
  ExpectSameDescription(d, ThroughText(d));
}

TEST(DescriptionTaskSpec, OtherExtraTextIsKeptBesideTheStatsWord) {
  EnvironmentDescription<double, int> d;
  d.state.dimensions = {{.min = 0.0, .max = 1.0, .average = 0.5, .standard_deviation = 0.1}};
  d.action.dimensions = {{.min = 0, .max = 1}};
  std::optional<std::string> extra = "Name=Mountain-Car  by someone ";
  const auto back = ThroughText(d, &extra);
  ExpectSameDescription(d, back);
  EXPECT_EQ(extra, "Name=Mountain-Car  by someone ");
}

TEST(DescriptionTaskSpec, StatsWordIsFoundAnywhereInExtraAndRemovedWithOneSpace) {
  const auto parsed = taskspec::Parse(
      "VERSION RL-Glue-3.0 PROBLEMTYPE episodic DISCOUNTFACTOR 1 OBSERVATIONS DOUBLES (0 1) ACTIONS INTS (0 1) "
      "REWARDS (-1 1) EXTRA made by hand rlbridge:stats=0.25,0.5|?,?|?,? for a test");
  std::optional<std::string> extra;
  const auto d = DescriptionFromTaskSpec<double, int>(std::get<taskspec::TaskSpec>(parsed), "test", &extra);
  EXPECT_EQ(extra, "made by hand for a test");
  EXPECT_EQ(d.state.dimensions[0].average, 0.25);
  EXPECT_EQ(d.state.dimensions[0].standard_deviation, 0.5);
}

TEST(DescriptionTaskSpec, DescriptionWithoutStatsWritesNoStatsWord) {
  std::optional<std::string> extra = "rlbridge grid";
  EXPECT_TRUE(EmitTaskSpec(GridLike(), extra).ends_with(" EXTRA rlbridge grid"));
  ExpectSameDescription(GridLike(), ThroughText(GridLike(), &extra));
  EXPECT_EQ(extra, "rlbridge grid");
}

TEST(DescriptionTaskSpec, StatsWordWithTheWrongNumberOfEntriesIsRefused) {
  const auto parsed = taskspec::Parse(
      "VERSION RL-Glue-3.0 PROBLEMTYPE episodic DISCOUNTFACTOR 1 OBSERVATIONS DOUBLES (2 0 1) ACTIONS INTS (0 1) "
      "REWARDS (-1 1) EXTRA rlbridge:stats=0,1|?,?|?,?");
  try {
    DescriptionFromTaskSpec<double, int>(std::get<taskspec::TaskSpec>(parsed), "test");
    FAIL() << "accepted one observation entry for two dimensions";
  } catch (const TaskSpecMismatch& error) {
    EXPECT_NE(std::string(error.what()).find("has 1 observation entries, but the spec has 2"), std::string::npos)
        << error.what();
  }
}

TEST(DescriptionTaskSpec, StatsWordWithAWordForANumberIsRefused) {
  const auto parsed = taskspec::Parse(
      "VERSION RL-Glue-3.0 PROBLEMTYPE episodic DISCOUNTFACTOR 1 OBSERVATIONS DOUBLES (0 1) ACTIONS INTS (0 1) "
      "REWARDS (-1 1) EXTRA rlbridge:stats=big,1|?,?|?,?");
  EXPECT_THROW((DescriptionFromTaskSpec<double, int>(std::get<taskspec::TaskSpec>(parsed), "test")), TaskSpecMismatch);
}

TEST(DescriptionTaskSpec, IntAgentGivenADoublesSpecSaysWhatItGotAndWhatItNeeds) {
  const auto parsed = taskspec::Parse(
      "VERSION RL-Glue-3.0 PROBLEMTYPE episodic DISCOUNTFACTOR 1 OBSERVATIONS DOUBLES (-1.2 0.5) (-.07 .07) "
      "ACTIONS INTS (0 2) REWARDS (-1 0) EXTRA");
  try {
    DescriptionFromTaskSpec<int, int>(std::get<taskspec::TaskSpec>(parsed), "q-learning");
    FAIL() << "an int/int agent accepted double observations";
  } catch (const TaskSpecMismatch& error) {
    EXPECT_STREQ(error.what(),
                 "q-learning needs (int state, int action) but the task spec has 2 double observations and 1 int "
                 "action, i.e. (double state, int action)");
  }
}

TEST(DescriptionTaskSpec, MixedObservationsDescribeADoubleStateWithTheIntsFirst) {
  const auto spec = std::get<taskspec::TaskSpec>(taskspec::Parse(
      "VERSION RL-Glue-3.0 PROBLEMTYPE episodic DISCOUNTFACTOR 1 OBSERVATIONS INTS (0 5) (NEGINF 3) DOUBLES (-1 1) "
      "ACTIONS INTS (0 2) REWARDS (-1 0) EXTRA"));
  EXPECT_FALSE(FitsProblemType(spec, ProblemTypeOf<int, int>()));
  EXPECT_TRUE(FitsProblemType(spec, ProblemTypeOf<double, int>()));
  EXPECT_FALSE(FitsProblemType(spec, ProblemTypeOf<double, double>()));
  EXPECT_EQ(DescribeShape(spec),
            "2 int observations + 1 double observation and 1 int action, i.e. (double state, int action)");

  const auto description = DescriptionFromTaskSpec<double, int>(spec, "test");
  ASSERT_EQ(description.state.Dimensionality(), 3u);
  EXPECT_EQ(description.state.dimensions[0].min, 0.0);
  EXPECT_EQ(description.state.dimensions[0].max, 5.0);
  EXPECT_EQ(description.state.dimensions[1].min, -std::numeric_limits<double>::infinity());
  EXPECT_EQ(description.state.dimensions[1].max, 3.0);
  EXPECT_EQ(description.state.dimensions[2].min, -1.0);
  EXPECT_EQ(description.state.dimensions[2].max, 1.0);
  EXPECT_EQ(description.action.Dimensionality(), 1u);
}

TEST(DescriptionTaskSpec, MixedActionsFitNoProblemType) {
  const auto spec = std::get<taskspec::TaskSpec>(taskspec::Parse(
      "VERSION RL-Glue-3.0 PROBLEMTYPE episodic DISCOUNTFACTOR 1 OBSERVATIONS DOUBLES (0 1) ACTIONS INTS (0 2) "
      "DOUBLES (0 1) REWARDS (-1 0) EXTRA"));
  EXPECT_FALSE(FitsProblemType(spec, ProblemTypeOf<double, int>()));
  EXPECT_FALSE(FitsProblemType(spec, ProblemTypeOf<double, double>()));
  EXPECT_EQ(DescribeShape(spec), "1 double observation and 1 int action + 1 double action");
}

TEST(DescriptionTaskSpec, ANonTaskSpec3GivesAnEmptyDescriptionAndANote) {
  const auto task = DescribeTaskForAgent<int, int>("sample task spec", "test");
  EXPECT_FALSE(task.from_task_spec);
  EXPECT_EQ(task.description.state.Dimensionality(), 0u);
  EXPECT_NE(task.note.find("'sample task spec' is not a Task Spec 3.0 (no VERSION)"), std::string::npos) << task.note;
}

TEST(DescriptionTaskSpec, ABrokenTaskSpec3IsRefusedWithTheParserPosition) {
  try {
    DescribeTaskForAgent<int, int>("VERSION RL-Glue-3.0 PROBLEMTYPE episodic DISCOUNTFACTOR 7", "q-learning");
    FAIL() << "accepted a broken spec";
  } catch (const TaskSpecMismatch& error) {
    EXPECT_NE(std::string(error.what()).find("q-learning cannot read the task spec"), std::string::npos);
    EXPECT_NE(std::string(error.what()).find("at byte"), std::string::npos) << error.what();
  }
}

TEST(DescriptionTaskSpec, DescriptionsNoSpecCanHoldAreRejected) {
  EnvironmentDescription<double, double> d;
  d.state.dimensions = {{.min = std::numeric_limits<double>::quiet_NaN(), .max = 1.0}};
  EXPECT_THROW(TaskSpecFromDescription(d), std::invalid_argument);
  d.state.dimensions = {{.min = kInf, .max = kInf}};
  EXPECT_THROW(TaskSpecFromDescription(d), std::invalid_argument);
  d.state.dimensions = {};
  d.discount = 1.5;
  EXPECT_THROW(TaskSpecFromDescription(d), std::invalid_argument);
}

}  // namespace
}  // namespace rlbridge::proxies
