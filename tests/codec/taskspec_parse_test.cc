// Parse: the grammar of the reference C parser (shared/reference/TASKSPEC.md), our documented
// departures from it, and the errors a user gets. One behaviour per test, each on a literal string.
#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>
#include <string>
#include <string_view>

#include "codec/taskspec/taskspec.h"

namespace rlbridge::taskspec {
namespace {

constexpr std::string_view kHead = "VERSION RL-Glue-3.0 PROBLEMTYPE episodic DISCOUNTFACTOR 1 ";

// A spec whose observation section is `observations`, actions one int (0 1), reward (0 1).
std::string WithObservations(std::string_view observations) {
  return std::string(kHead) + "OBSERVATIONS " + std::string(observations) +
         " ACTIONS INTS (0 1) REWARDS (0 1) EXTRA x";
}

TaskSpec ParseOk(std::string_view text) {
  ParseResult result = Parse(text);
  if (auto* error = std::get_if<ParseError>(&result)) ADD_FAILURE() << error->Message() << "\n  in: " << text;
  if (std::get_if<NotTaskSpec3>(&result)) ADD_FAILURE() << "NotTaskSpec3 for: " << text;
  auto* spec = std::get_if<TaskSpec>(&result);
  return spec ? *spec : TaskSpec{};
}

ParseError ParseFails(std::string_view text) {
  ParseResult result = Parse(text);
  auto* error = std::get_if<ParseError>(&result);
  if (!error) {
    ADD_FAILURE() << "expected a ParseError for: " << text;
    return {};
  }
  return *error;
}

std::size_t Offset(std::string_view text, std::string_view needle) {
  const std::size_t at = text.find(needle);
  EXPECT_NE(at, std::string_view::npos) << needle;
  return at;
}

TEST(TaskSpecParse, ReadsEveryFieldOfAFullSpec) {
  const TaskSpec spec = ParseOk(
      "VERSION RL-Glue-3.0 PROBLEMTYPE continuing DISCOUNTFACTOR .9 OBSERVATIONS INTS (3 0 1) (1 3) "
      "DOUBLES (2 -1.2 0.5) CHARCOUNT 1024 ACTIONS INTS (0 4) DOUBLES (NEGINF UNSPEC) CHARCOUNT 8 "
      "REWARDS (-5.0 5.0) EXTRA some text");
  EXPECT_EQ(spec.problem_type, "continuing");
  EXPECT_EQ(spec.problem_kind(), ProblemKind::kContinuing);
  EXPECT_EQ(spec.discount_factor, 0.9);
  EXPECT_EQ(spec.observations.ints, (std::vector<RepeatedRange<std::int32_t>>{{3, {0, 1}}, {1, {1, 3}}}));
  EXPECT_EQ(spec.observations.doubles, (std::vector<RepeatedRange<double>>{{2, {-1.2, 0.5}}}));
  EXPECT_EQ(spec.ObservationCharCount(), 1024);
  EXPECT_EQ(spec.actions.ints, (std::vector<RepeatedRange<std::int32_t>>{{1, {0, 4}}}));
  EXPECT_EQ(spec.actions.doubles,
            (std::vector<RepeatedRange<double>>{{1, {DoubleBound::NegInf(), DoubleBound::Unspec()}}}));
  EXPECT_EQ(spec.ActionCharCount(), 8);
  EXPECT_EQ(spec.reward, (DoubleRange{-5.0, 5.0}));
  EXPECT_EQ(spec.extra, "some text");
}

TEST(TaskSpecParse, AccessorsIndexDimensionsWithRepeatCountsExpanded) {
  const TaskSpec spec = ParseOk(WithObservations("INTS (2 0 1) (-5 3) DOUBLES (3 -1 UNSPEC)"));
  ASSERT_EQ(spec.NumIntObservations(), 3u);
  EXPECT_EQ(spec.IntObservation(0), (IntRange{0, 1}));
  EXPECT_EQ(spec.IntObservation(1), (IntRange{0, 1}));
  EXPECT_EQ(spec.IntObservation(2), (IntRange{-5, 3}));
  ASSERT_EQ(spec.NumDoubleObservations(), 3u);
  EXPECT_EQ(spec.DoubleObservation(2), (DoubleRange{-1.0, DoubleBound::Unspec()}));
  EXPECT_EQ(spec.NumIntActions(), 1u);
  EXPECT_EQ(spec.NumDoubleActions(), 0u);
  EXPECT_THROW(spec.IntObservation(3), std::out_of_range);
  EXPECT_THROW(spec.DoubleAction(0), std::out_of_range);
}

TEST(TaskSpecParse, IntegersAreReadLikeStrtolBase0) {
  const TaskSpec spec = ParseOk(WithObservations("INTS (0x10 010) (-0X1f +7) (0 -2147483648) (2147483647 0)"));
  EXPECT_EQ(spec.observations.ints,
            (std::vector<RepeatedRange<std::int32_t>>{{1, {16, 8}},
                                                      {1, {-31, 7}},
                                                      {1, {0, std::numeric_limits<std::int32_t>::min()}},
                                                      {1, {std::numeric_limits<std::int32_t>::max(), 0}}}));
}

TEST(TaskSpecParse, RejectsIntegersThatAreNotStrtolNumbersOrExceed32Bits) {
  for (std::string_view bad : {"08", "0x", "1.5", "1e3", "--1", "+-1", "0x-1", "2147483648", "-2147483649",
                               "99999999999999999999999"}) {
    const std::string text = WithObservations("INTS (" + std::string(bad) + " 1)");
    const ParseError error = ParseFails(text);
    EXPECT_EQ(error.byte, Offset(text, "(" + std::string(bad)) + 1) << bad;
    EXPECT_NE(error.expected.find("minimum"), std::string::npos) << error.Message();
  }
}

TEST(TaskSpecParse, DoublesAreReadLikeStrtod) {
  const TaskSpec spec = ParseOk(WithObservations("DOUBLES (.07 1e3) (-.5 5.) (0x1p-3 +2E-2) (-0 1)"));
  EXPECT_EQ(spec.observations.doubles, (std::vector<RepeatedRange<double>>{
                                           {1, {0.07, 1000.0}}, {1, {-0.5, 5.0}}, {1, {0.125, 0.02}}, {1, {-0.0, 1.0}}}));
}

// TASKSPEC.md: "-inf (numeric infinity!) are accepted; tokens starting with a letter must be
// special words" (probe 6). A numeric infinity is a value, not the special word NEGINF.
TEST(TaskSpecParse, SignedInfinityIsANumberNotASpecialWord) {
  const TaskSpec spec = ParseOk(WithObservations("DOUBLES (-inf +Infinity)"));
  ASSERT_EQ(spec.observations.doubles.size(), 1u);
  const DoubleRange range = spec.observations.doubles[0].range;
  ASSERT_TRUE(range.min.is_value());
  EXPECT_EQ(range.min.value(), -std::numeric_limits<double>::infinity());
  ASSERT_TRUE(range.max.is_value());
  EXPECT_EQ(range.max.value(), std::numeric_limits<double>::infinity());
  EXPECT_NE(range.min, DoubleBound::NegInf());
}

TEST(TaskSpecParse, RejectsBareInfinityNanAndDoublesOutOfRange) {
  for (std::string_view bad : {"inf", "nan", "-nan", "+nan", "1e999", "-1e999", "1e-999", "1e", "0x", "1.2.3"}) {
    const std::string text = WithObservations("DOUBLES (" + std::string(bad) + " 1)");
    const ParseError error = ParseFails(text);
    EXPECT_EQ(error.byte, Offset(text, "(" + std::string(bad)) + 1) << bad;
  }
}

// The numbers are read from the string_view alone: strtod on the underlying buffer would read on.
TEST(TaskSpecParse, DoesNotReadPastTheEndOfTheView) {
  const std::string buffer = std::string(kHead.substr(0, kHead.size() - 2)) + "0.5e9 OBSERVATIONS";
  const std::string_view view = std::string_view(buffer).substr(0, buffer.find("e9"));
  const ParseError error = ParseFails(view);
  EXPECT_EQ(error.byte, view.size());
  EXPECT_EQ(error.expected, "OBSERVATIONS");  // 0.5e9 would be "a discount factor in [0, 1]"
  EXPECT_EQ(error.found, "end of input");
}

TEST(TaskSpecParse, KeywordsAndSpecialWordsAreCaseInsensitive) {
  const TaskSpec spec = ParseOk(
      "version RL-Glue-3.0 problemtype episodic discountfactor 1 observations ints (neginf 1) "
      "Doubles (0 PosInf) actions charcount 3 rewards (unspec 1) extra lowercase");
  EXPECT_EQ(spec.observations.ints[0].range.min, IntBound::NegInf());
  EXPECT_EQ(spec.observations.doubles[0].range.max, DoubleBound::PosInf());
  EXPECT_EQ(spec.ActionCharCount(), 3);
  EXPECT_EQ(spec.reward.min, DoubleBound::Unspec());
}

TEST(TaskSpecParse, VersionValueIsCaseSensitive) {
  const std::string text = WithObservations("").replace(8, 11, "rl-glue-3.0");
  EXPECT_EQ(Parse(text), ParseResult(NotTaskSpec3{text, "rl-glue-3.0"}));
}

TEST(TaskSpecParse, ProblemTypeIsKeptVerbatimAndClassifiedCaseSensitively) {
  const std::string text = WithObservations("").replace(kHead.find("episodic"), 8, "Episodic");
  const TaskSpec spec = ParseOk(text);
  EXPECT_EQ(spec.problem_type, "Episodic");
  EXPECT_EQ(spec.problem_kind(), ProblemKind::kOther);
  EXPECT_EQ(ParseOk(WithObservations("")).problem_kind(), ProblemKind::kEpisodic);
}

TEST(TaskSpecParse, SectionPartsMayComeInAnyOrder) {
  const TaskSpec spec = ParseOk(WithObservations("CHARCOUNT 2 DOUBLES (0 1) INTS (2 0 5)"));
  EXPECT_EQ(spec.observations.ints, (std::vector<RepeatedRange<std::int32_t>>{{2, {0, 5}}}));
  EXPECT_EQ(spec.observations.doubles, (std::vector<RepeatedRange<double>>{{1, {0.0, 1.0}}}));
  EXPECT_EQ(spec.ObservationCharCount(), 2);
}

TEST(TaskSpecParse, TuplesNeedNoSpaceBetweenThemAndMayHaveSpacesInside) {
  const TaskSpec spec = ParseOk(WithObservations("INTS (0 1)(2 -5 3)( 2 -5 POSINF ) DOUBLES (NEGINF 1 )"));
  EXPECT_EQ(spec.observations.ints, (std::vector<RepeatedRange<std::int32_t>>{
                                        {1, {0, 1}}, {2, {-5, 3}}, {2, {-5, IntBound::PosInf()}}}));
  EXPECT_EQ(spec.NumDoubleObservations(), 1u);
}

TEST(TaskSpecParse, NewlinesAndTabsSeparateTokens) {
  const TaskSpec spec = ParseOk(
      "\tVERSION RL-Glue-3.0\nPROBLEMTYPE episodic DISCOUNTFACTOR\t.7 OBSERVATIONS INTS (0\t1) CHARCOUNT 32\n\t\t "
      "ACTIONS INTS (0 1) REWARDS (0 1)\r\nEXTRA\n\ttext\n");
  EXPECT_EQ(spec.ObservationCharCount(), 32);
  EXPECT_EQ(spec.extra, "text\n");
}

TEST(TaskSpecParse, EmptySectionsAreAllowed) {
  const TaskSpec spec = ParseOk(std::string(kHead) + "OBSERVATIONS INTS ACTIONS REWARDS (0 1) EXTRA x");
  EXPECT_EQ(spec.NumIntObservations(), 0u);
  EXPECT_EQ(spec.NumIntActions(), 0u);
}

// TASKSPEC.md "Bugs with repeated tuples": the C parser rejects this; Java and Python read
// repeat 2, min NEGINF, max 5, which is what the template says it means.
TEST(TaskSpecParse, RepeatedTupleWithNegInfMinimumKeepsRepeatMinAndMax) {
  const TaskSpec spec = ParseOk(WithObservations("INTS (2 NEGINF 5) DOUBLES (3 NEGINF 0.5)"));
  EXPECT_EQ(spec.observations.ints, (std::vector<RepeatedRange<std::int32_t>>{{2, {IntBound::NegInf(), 5}}}));
  EXPECT_EQ(spec.observations.doubles, (std::vector<RepeatedRange<double>>{{3, {DoubleBound::NegInf(), 0.5}}}));
}

// Same bug section: C turns this into (2 UNSPEC UNSPEC) and loses the 5; Java and Python keep it.
TEST(TaskSpecParse, RepeatedTupleWithUnspecMinimumKeepsTheMaximum) {
  const TaskSpec spec = ParseOk(WithObservations("INTS (2 UNSPEC 5)"));
  EXPECT_EQ(spec.observations.ints, (std::vector<RepeatedRange<std::int32_t>>{{2, {IntBound::Unspec(), 5}}}));
}

TEST(TaskSpecParse, ExtraKeepsInnerAndTrailingSpacesAfterSkippingTheSeparator) {
  const std::string text = std::string(kHead) + "OBSERVATIONS ACTIONS REWARDS (0 1) EXTRA   keeps   inner  spacing  ";
  EXPECT_EQ(ParseOk(text).extra, "keeps   inner  spacing  ");
}

TEST(TaskSpecParse, ExtraMayContainKeywordsAndParentheses) {
  const std::string text = std::string(kHead) + "OBSERVATIONS ACTIONS REWARDS (0 1) EXTRA EXTRA (1 2) REWARDS";
  EXPECT_EQ(ParseOk(text).extra, "EXTRA (1 2) REWARDS");
}

TEST(TaskSpecParse, NothingOrOnlySpacesAfterExtraMeansNoExtra) {
  const std::string base = std::string(kHead) + "OBSERVATIONS ACTIONS REWARDS (0 1) EXTRA";
  EXPECT_EQ(ParseOk(base).extra, std::nullopt);
  EXPECT_EQ(ParseOk(base + "   ").extra, std::nullopt);
}

// The reference C encoder and dotRL's encoder end a spec without extra right after REWARDS.
TEST(TaskSpecParse, SpecEndingAfterTheRewardRangeHasNoExtra) {
  const std::string base = std::string(kHead) + "OBSERVATIONS INTS (0 3) ACTIONS INTS (0 1) REWARDS (-1 0)";
  const TaskSpec spec = ParseOk(base);
  EXPECT_EQ(spec.extra, std::nullopt);
  EXPECT_EQ(spec.NumIntObservations(), 1u);
  EXPECT_EQ(ParseOk(base + "  \n"), spec);
  EXPECT_EQ(ParseOk(base + " EXTRA"), spec);
}

TEST(TaskSpecParse, OtherVersionsAreNotTaskSpec3AndKeepTheVersionWord) {
  const std::string text = "VERSION Real-Time-Strategy-1.0 <anything at all>";
  EXPECT_EQ(Parse(text), ParseResult(NotTaskSpec3{text, "Real-Time-Strategy-1.0"}));
}

TEST(TaskSpecParse, StringsWithoutVersionAreNotTaskSpec3WithoutAVersion) {
  for (std::string text : {"", "   ", "sample task spec", "2:e:2_[f,f]_[-1.2,.6]_[-.07,.07]:1_[i]_[0,2]:[-1,0]",
                           "VERSION", "VERSION   ", "VERSIONRL-Glue-3.0 PROBLEMTYPE episodic"}) {
    EXPECT_EQ(Parse(text), ParseResult(NotTaskSpec3{text, std::nullopt})) << text;
  }
}

TEST(TaskSpecParse, ErrorMessageNamesTheByteWhatWasExpectedAndWhatWasFound) {
  const std::string text = WithObservations("INTS (0 1 2 X)");
  const ParseError error = ParseFails(text);
  const std::size_t open = Offset(text, "(0 1 2 X)");
  EXPECT_EQ(error.Message(), "at byte " + std::to_string(open + 7) + ": expected ')' closing the range started at byte " +
                                 std::to_string(open) + ", got 'X'");
}

TEST(TaskSpecParse, ErrorQuotesControlBytesEscaped) {
  const std::string text = WithObservations(std::string("INTS (0 \x01\xff)"));
  EXPECT_EQ(ParseFails(text).found, "'\\x01\\xff'");
}

struct Rejection {
  std::string_view name;
  std::string text;
  std::string_view error_at;  // the error points at the first occurrence of this
  std::string_view expected_mentions;
};

// Every rejection of TASKSPEC.md "Rejected (-1)", with the position and reason we report.
TEST(TaskSpecParse, RejectsWhatTheReferenceCParserRejects) {
  const std::string full_tail = " ACTIONS INTS (0 1) REWARDS (0 1) EXTRA x";
  const Rejection rejections[] = {
      {"other word where EXTRA belongs", std::string(kHead) + "OBSERVATIONS ACTIONS REWARDS (0 1) MORE text", "MORE",
       "EXTRA"},
      {"discount above 1", "VERSION RL-Glue-3.0 PROBLEMTYPE episodic DISCOUNTFACTOR 1.5 OBSERVATIONS" + full_tail,
       "1.5", "discount factor in [0, 1]"},
      {"negative discount", "VERSION RL-Glue-3.0 PROBLEMTYPE episodic DISCOUNTFACTOR -0.1 OBSERVATIONS" + full_tail,
       "-0.1", "discount factor"},
      {"discount starting with a letter",
       "VERSION RL-Glue-3.0 PROBLEMTYPE episodic DISCOUNTFACTOR inf OBSERVATIONS" + full_tail, "inf",
       "discount factor"},
      {"repeat count 0", WithObservations("DOUBLES (0 -0.07 0.07)"), "0 -0.07", "repeat count"},
      {"negative repeat count", WithObservations("INTS (-2 0 1)"), "-2", "repeat count"},
      {"special word as repeat count", WithObservations("INTS (UNSPEC 0 1)"), "UNSPEC", "repeat count"},
      {"POSINF as a minimum", WithObservations("INTS (POSINF 1)"), "POSINF", "minimum"},
      {"NEGINF as a maximum", WithObservations("DOUBLES (0 NEGINF)"), "NEGINF", "maximum"},
      {"1-element tuple", WithObservations("INTS (5)"), ")", "two bounds (min max) or three (repeat min max)"},
      {"empty tuple", WithObservations("INTS ()"), ")", "two bounds (min max) or three (repeat min max)"},
      {"tuple inside a tuple", WithObservations("INTS (0 (1 2))"), "(1 2)", "a bound in the range started at byte"},
      {"4-element tuple", WithObservations("INTS (0 1 2 3)"), "3)", "')' closing the range started at byte"},
      {"unclosed tuple", std::string(kHead) + "OBSERVATIONS INTS (0 1", "", "')' closing"},
      {"repeat count in REWARDS", std::string(kHead) + "OBSERVATIONS ACTIONS REWARDS (3 0 1) EXTRA", "1) EXTRA",
       "REWARDS takes exactly (min max)"},
      {"negative CHARCOUNT", WithObservations("CHARCOUNT -1"), "-1", "char count"},
      {"unknown section word", WithObservations("FLOATS (0 1)"), "FLOATS", "INTS, DOUBLES, CHARCOUNT or ACTIONS"},
      {"missing ACTIONS", std::string(kHead) + "OBSERVATIONS INTS (0 1) REWARDS (0 1) EXTRA", "REWARDS",
       "INTS, DOUBLES, CHARCOUNT or ACTIONS in OBSERVATIONS"},
      {"missing PROBLEMTYPE", "VERSION RL-Glue-3.0 DISCOUNTFACTOR 1 OBSERVATIONS" + full_tail, "DISCOUNTFACTOR",
       "PROBLEMTYPE"},
      {"reward without parentheses", std::string(kHead) + "OBSERVATIONS ACTIONS REWARDS 0 1 EXTRA", "0 1",
       "'(' opening the reward range"},
      {"no space after a keyword", WithObservations("INTS(0 1)"), "(0 1)", "whitespace after INTS"},
      {"no space before EXTRA", std::string(kHead) + "OBSERVATIONS ACTIONS REWARDS (0 1)EXTRA", "EXTRA",
       "whitespace after the reward range"},
      {"text glued to EXTRA", std::string(kHead) + "OBSERVATIONS ACTIONS REWARDS (0 1) EXTRAtext", "EXTRAtext",
       "EXTRA"},
      // Not probed in C (its section search would see only the first); see ParseSpace.
      {"INTS twice", WithObservations("INTS (0 1) DOUBLES (0 1) INTS (2 3)"), "INTS (2 3)", "at most one INTS"},
  };
  for (const Rejection& rejection : rejections) {
    SCOPED_TRACE(rejection.name);
    const ParseError error = ParseFails(rejection.text);
    const std::size_t at = rejection.error_at.empty() ? rejection.text.size() : Offset(rejection.text, rejection.error_at);
    EXPECT_EQ(error.byte, at) << error.Message();
    EXPECT_NE(error.expected.find(rejection.expected_mentions), std::string::npos) << error.Message();
    EXPECT_NE(error.Message().find("at byte " + std::to_string(at) + ": expected "), std::string::npos);
  }
}

}  // namespace
}  // namespace rlbridge::taskspec
