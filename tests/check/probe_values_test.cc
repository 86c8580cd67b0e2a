// The data the batteries send and the checks they apply to replies, as pure functions.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "codec/taskspec/taskspec.h"
#include "proxies/conformance/probe_values.h"
#include "proxies/conformance/report.h"

namespace rlbridge::conformance {
namespace {

taskspec::TaskSpec DefaultSpec() { return std::get<taskspec::TaskSpec>(taskspec::Parse(kDefaultAgentTaskSpec)); }

TEST(ProbeValues, DefaultAgentTaskSpecHasIntsAndDoublesObservedAndOneIntAction) {
  const taskspec::TaskSpec spec = DefaultSpec();
  EXPECT_EQ(spec.NumIntObservations(), 2u);
  EXPECT_EQ(spec.NumDoubleObservations(), 1u);
  EXPECT_EQ(spec.NumIntActions(), 1u);
  EXPECT_EQ(spec.NumDoubleActions(), 0u);
}

TEST(ProbeValues, ValuesInsideStayInsideEveryRangeAndChangeWithTheStep) {
  const taskspec::Space& space = DefaultSpec().observations;
  for (std::uint32_t step = 0; step < 12; ++step) EXPECT_FALSE(OutsideOf(space, ValueInside(space, step))) << step;
  EXPECT_NE(ValueInside(space, 0), ValueInside(space, 1));
}

TEST(ProbeValues, OutsideOfNamesTheElementOutOfRange) {
  const taskspec::Space& actions = DefaultSpec().actions;
  EXPECT_EQ(OutsideOf(actions, wire::AbstractType{.ints = {4}, .doubles = {}, .chars = {}}), "ints[0] = 4 outside (0 3)");
  EXPECT_TRUE(OutsideOf(actions, wire::AbstractType{}).has_value());  // wrong shape: no int at all
}

TEST(ProbeValues, NanIsOutsideEvenAWidenedRangeButInfinityIsInside) {
  const taskspec::Space wide = Widened(DefaultSpec().observations);
  wire::AbstractType value = ValueInside(wide, 0);
  value.ints = {std::numeric_limits<std::int32_t>::min(), std::numeric_limits<std::int32_t>::max()};
  value.doubles = {-std::numeric_limits<double>::infinity()};
  EXPECT_FALSE(OutsideOf(wide, value));
  value.doubles = {std::nan("")};
  EXPECT_TRUE(OutsideOf(wide, value).has_value());
}

TEST(ProbeValues, LargeValueIs600KilobytesOnTheWireForEveryKindOfSpace) {
  taskspec::Space ints_only, doubles_only;
  ints_only.ints.push_back({1, {0, 3}});
  doubles_only.doubles.push_back({1, {0.0, 1.0}});
  for (const taskspec::Space& like : {DefaultSpec().observations, ints_only, doubles_only, taskspec::Space{}}) {
    const taskspec::Space large = LargeSpaceLike(like);
    const wire::AbstractType value = ValueInside(large, 0);
    EXPECT_EQ(value.WireSize(), kLargeWireBytes);
    EXPECT_FALSE(OutsideOf(large, value));
  }
  EXPECT_EQ(ValueInside(LargeSpaceLike(DefaultSpec().observations), 0).ints.size(), 50'000u);
}

TEST(ProbeValues, ExtremeIntsAreEachDimensionsOwnBounds) {
  taskspec::Space space;
  space.ints.push_back({1, {0, 49}});
  space.ints.push_back({1, {taskspec::IntBound::NegInf(), 7}});
  const std::vector<wire::AbstractType> extremes = ExtremeIntsInside(space);
  ASSERT_EQ(extremes.size(), 2u);
  EXPECT_EQ(extremes[0].ints, (std::vector<std::int32_t>{0, std::numeric_limits<std::int32_t>::min()}));
  EXPECT_EQ(extremes[1].ints, (std::vector<std::int32_t>{49, 7}));
  for (const auto& value : extremes) EXPECT_FALSE(OutsideOf(space, value));
}

TEST(ProbeValues, ExtremeDoublesAreTheBoundsThenMinusZeroAndADenormalWhereAllowed) {
  taskspec::Space space;
  space.doubles.push_back({1, {-1.5, 1.5}});
  space.doubles.push_back({1, {2.0, taskspec::DoubleBound::PosInf()}});
  const std::vector<wire::AbstractType> extremes = ExtremeDoublesInside(space);
  ASSERT_EQ(extremes.size(), 4u);
  EXPECT_EQ(extremes[0].doubles, (std::vector<double>{-1.5, 2.0}));
  EXPECT_EQ(extremes[1].doubles, (std::vector<double>{1.5, std::numeric_limits<double>::max()}));
  EXPECT_TRUE(std::signbit(extremes[2].doubles[0]));  // -0.0 in (-1.5 1.5) only
  EXPECT_EQ(extremes[3].doubles[0], std::numeric_limits<double>::denorm_min());
  for (const auto& value : extremes) EXPECT_FALSE(OutsideOf(space, value));
}

TEST(ProbeValues, ExtremeRewardsAreTheRewardRangesBounds) {
  EXPECT_EQ(ExtremeRewardsInside({-1.0, 0.0}).size(), 3u);  // -1, 0, -0 (no positive denormal)
  EXPECT_EQ(ExtremeRewardsInside({-1.0, 0.0})[1], 0.0);
  const std::vector<double> open = ExtremeRewardsInside({taskspec::DoubleBound::Unspec(), taskspec::DoubleBound::Unspec()});
  EXPECT_EQ(open.front(), -std::numeric_limits<double>::max());
  EXPECT_EQ(open[1], std::numeric_limits<double>::max());
}

TEST(ProbeValues, Utf8MessageIsMultiByteAndValid) {
  EXPECT_TRUE(IsValidUtf8(kUtf8Message));
  EXPECT_FALSE(IsAscii(kUtf8Message));
  EXPECT_EQ(kUtf8Message.size(), 17u);
  // Cut inside the last character, as a character-counted length cuts it.
  EXPECT_FALSE(IsValidUtf8(kUtf8Message.substr(0, 16)));
  EXPECT_EQ(LongAsciiMessage().size(), 100u * 1024u);
}

TEST(Report, FailureAnywhereFailsTheReportAndSkipsDoNot) {
  Report report("agent");
  report.Add("a", Verdict::kPass, "ok");
  report.Add("b", Verdict::kSkip, "not run");
  EXPECT_FALSE(report.HasFailure());
  report.Add("c", Verdict::kFail, "why");
  EXPECT_TRUE(report.HasFailure());
  EXPECT_NE(FormatTable(report).find("c      FAIL    why"), std::string::npos) << FormatTable(report);
  EXPECT_NE(FormatJson(report).find("\"passed\": false"), std::string::npos);
}

TEST(Report, RefusalIsNotAFailureAndIsCountedInTheSummary) {
  Report report("environment");
  report.Add("a", Verdict::kPass, "ok");
  report.Add("empty action", Verdict::kRefused, "closed");
  EXPECT_FALSE(report.HasFailure());
  EXPECT_NE(FormatTable(report).find("empty action  REFUSED closed"), std::string::npos) << FormatTable(report);
  EXPECT_NE(FormatTable(report).find("1 passed, 0 failed, 0 skipped, 1 refused"), std::string::npos);
  EXPECT_NE(FormatJson(report).find("\"result\": \"REFUSED\""), std::string::npos);
}

}  // namespace
}  // namespace rlbridge::conformance
