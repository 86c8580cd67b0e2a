// Emit and Validate, and the round trip Parse(Emit(x)) == x over seeded random task specs.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>

#include "codec/taskspec/taskspec.h"

namespace rlbridge::taskspec {
namespace {

TaskSpec Minimal() {
  TaskSpec spec;
  spec.reward = {0.0, 1.0};
  return spec;
}

TEST(TaskSpecEmit, WritesTheCanonicalForm) {
  TaskSpec spec;
  spec.problem_type = "continuing";
  spec.discount_factor = 0.9;
  spec.observations.ints = {{3, {0, 1}}, {1, {IntBound::NegInf(), 5}}};
  spec.observations.doubles = {{2, {-1.2, 0.5}}, {1, {-0.07, DoubleBound::PosInf()}}};
  spec.observations.char_count = 1024;
  spec.actions.ints = {{1, {0, 4}}};
  spec.reward = {-5.0, 5.0};
  spec.extra = "some  text ";
  EXPECT_EQ(Emit(spec),
            "VERSION RL-Glue-3.0 PROBLEMTYPE continuing DISCOUNTFACTOR 0.9 OBSERVATIONS INTS (3 0 1) (NEGINF 5) "
            "DOUBLES (2 -1.2 0.5) (-0.07 POSINF) CHARCOUNT 1024 ACTIONS INTS (0 4) REWARDS (-5 5) EXTRA some  text ");
}

TEST(TaskSpecEmit, AlwaysWritesExtraSoTheOutputParses) {
  const std::string text = Emit(Minimal());
  EXPECT_EQ(text, "VERSION RL-Glue-3.0 PROBLEMTYPE episodic DISCOUNTFACTOR 1 OBSERVATIONS ACTIONS REWARDS (0 1) EXTRA");
  EXPECT_EQ(Parse(text), ParseResult(Minimal()));
}

TEST(TaskSpecEmit, WritesNumbersInTheirShortestExactForm) {
  TaskSpec spec = Minimal();
  spec.discount_factor = 0.1 + 0.2;  // 0.30000000000000004, which %g would print as 0.3
  spec.observations.doubles = {{1, {std::numeric_limits<double>::denorm_min(), std::numeric_limits<double>::max()}},
                               {1, {1e22, 1.0 / 3}}};
  EXPECT_EQ(Emit(spec),
            "VERSION RL-Glue-3.0 PROBLEMTYPE episodic DISCOUNTFACTOR 0.30000000000000004 OBSERVATIONS DOUBLES "
            "(5e-324 1.7976931348623157e+308) (1e+22 0.3333333333333333) ACTIONS REWARDS (0 1) EXTRA");
  EXPECT_EQ(Parse(Emit(spec)), ParseResult(spec));
}

// A bare "inf" is not a number in the grammar (it starts with a letter), so +infinity gets its sign.
TEST(TaskSpecEmit, WritesNumericInfinitiesWithASign) {
  TaskSpec spec = Minimal();
  const double inf = std::numeric_limits<double>::infinity();
  spec.reward = {-inf, inf};
  const std::string text = Emit(spec);
  EXPECT_NE(text.find("REWARDS (-inf +inf) EXTRA"), std::string::npos) << text;
  EXPECT_EQ(Parse(text), ParseResult(spec));
}

TEST(TaskSpecValidate, AcceptsWhatParseProduces) {
  EXPECT_EQ(Validate(Minimal()), std::nullopt);
}

TEST(TaskSpecValidate, NamesEachFieldThatCannotRoundTrip) {
  const auto problem_with = [](auto change) {
    TaskSpec spec = Minimal();
    change(spec);
    return Validate(spec).value_or("<valid>");
  };
  EXPECT_EQ(problem_with([](TaskSpec& s) { s.problem_type = ""; }), "the problem type is empty");
  EXPECT_EQ(problem_with([](TaskSpec& s) { s.problem_type = "two words"; }),
            "the problem type 'two words' contains whitespace");
  EXPECT_EQ(problem_with([](TaskSpec& s) { s.discount_factor = 1.5; }),
            "the discount factor 1.500000 is outside [0, 1]");
  EXPECT_EQ(problem_with([](TaskSpec& s) { s.discount_factor = std::nan(""); }).find("discount factor"), 4u);
  EXPECT_EQ(problem_with([](TaskSpec& s) { s.observations.ints = {{1, {0, 1}}, {0, {0, 1}}}; }),
            "observations: int range 1 has repeat count 0 (must be >= 1)");
  EXPECT_EQ(problem_with([](TaskSpec& s) { s.actions.doubles = {{1, {DoubleBound::PosInf(), 1.0}}}; }),
            "actions: double range 0 has POSINF as its minimum");
  EXPECT_EQ(problem_with([](TaskSpec& s) { s.actions.ints = {{1, {0, IntBound::NegInf()}}}; }),
            "actions: int range 0 has NEGINF as its maximum");
  EXPECT_EQ(problem_with([](TaskSpec& s) { s.observations.doubles = {{1, {0.0, std::nan("")}}}; }),
            "observations: double range 0 has a NaN bound");
  EXPECT_EQ(problem_with([](TaskSpec& s) { s.observations.char_count = -1; }),
            "observations: char count -1 is negative");
  EXPECT_EQ(problem_with([](TaskSpec& s) { s.reward.max = DoubleBound::NegInf(); }),
            "the reward range has NEGINF as its maximum");
  EXPECT_EQ(problem_with([](TaskSpec& s) { s.extra = ""; }), "the extra text is empty (use nullopt for no extra)");
  EXPECT_EQ(problem_with([](TaskSpec& s) { s.extra = " leading"; }), "the extra text starts with whitespace");
}

// Random task specs over the whole value space Validate accepts: every bound kind, extreme and
// subnormal doubles, numeric infinities, -0, odd problem-type words, extra text with keywords,
// parentheses, newlines and trailing spaces.
class RandomTaskSpecs {
 public:
  explicit RandomTaskSpecs(std::uint64_t seed) : rng_(seed) {}

  TaskSpec Next() {
    TaskSpec spec;
    static const char* const kProblemTypes[] = {"episodic", "continuing", "Episodic", "other", "x(y)", "EXTRA",
                                                "\xc3\xa9pisode"};
    spec.problem_type = kProblemTypes[Below(std::size(kProblemTypes))];
    static const double kDiscounts[] = {0.0, -0.0, 1.0, 0.9, 0.1 + 0.2, std::numeric_limits<double>::denorm_min(),
                                        std::nextafter(1.0, 0.0)};
    spec.discount_factor = Below(3) == 0 ? Uniform01() : kDiscounts[Below(std::size(kDiscounts))];
    spec.observations = NextSpace();
    spec.actions = NextSpace();
    spec.reward = {NextBound<double>(/*is_min=*/true), NextBound<double>(/*is_min=*/false)};
    if (Below(4) != 0) spec.extra = NextExtra();
    return spec;
  }

 private:
  std::size_t Below(std::size_t n) { return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng_); }
  double Uniform01() { return std::uniform_real_distribution<double>(0.0, 1.0)(rng_); }

  Space NextSpace() {
    Space space;
    for (std::size_t i = Below(4); i > 0; --i) space.ints.push_back(NextRepeated<std::int32_t>());
    for (std::size_t i = Below(4); i > 0; --i) space.doubles.push_back(NextRepeated<double>());
    if (Below(2) == 0) space.char_count = static_cast<std::int32_t>(Below(3) == 0 ? Below(1u << 31) : Below(100));
    return space;
  }

  template <typename T>
  RepeatedRange<T> NextRepeated() {
    const auto repeat = static_cast<std::int32_t>(Below(4) == 0 ? 1 + Below((1u << 31) - 1) : 1 + Below(4));
    return {repeat, {NextBound<T>(/*is_min=*/true), NextBound<T>(/*is_min=*/false)}};
  }

  template <typename T>
  Bound<T> NextBound(bool is_min) {
    switch (Below(5)) {
      case 0: return Bound<T>::Unspec();
      case 1: return is_min ? Bound<T>::NegInf() : Bound<T>::PosInf();
      default: return NextValue<T>();
    }
  }

  template <typename T>
  T NextValue() {
    if constexpr (std::is_same_v<T, std::int32_t>) {
      static const std::int32_t kEdges[] = {0, -1, 1, std::numeric_limits<std::int32_t>::min(),
                                            std::numeric_limits<std::int32_t>::max()};
      if (Below(4) == 0) return kEdges[Below(std::size(kEdges))];
      return static_cast<std::int32_t>(static_cast<std::uint32_t>(rng_()));
    } else {
      const double inf = std::numeric_limits<double>::infinity();
      static const double kEdges[] = {0.0, -0.0, -0.07, 0.07, 1e22, -1e-300, inf, -inf,
                                      std::numeric_limits<double>::max(), std::numeric_limits<double>::lowest(),
                                      std::numeric_limits<double>::denorm_min(), std::numeric_limits<double>::min()};
      switch (Below(3)) {
        case 0: return kEdges[Below(std::size(kEdges))];
        case 1: return std::uniform_real_distribution<double>(-1e3, 1e3)(rng_);
        default:
          while (true) {  // any bit pattern but NaN
            const double value = std::bit_cast<double>(static_cast<std::uint64_t>(rng_()));
            if (!std::isnan(value)) return value;
          }
      }
    }
  }

  std::string NextExtra() {
    static const char* const kPieces[] = {"Name=Mountain-Car", " ", "  ", "EXTRA", "(0 1)", ")", "\n", "\t",
                                          "REWARDS", "\xff", "x"};
    std::string extra = "x";  // never empty, never leading whitespace: what Parse can return
    for (std::size_t i = Below(6); i > 0; --i) extra += kPieces[Below(std::size(kPieces))];
    return extra;
  }

  std::mt19937_64 rng_;
};

TEST(TaskSpecRoundTrip, ParseOfEmitGivesBackEveryRandomSpec) {
  constexpr std::uint64_t kSeed = 20240607;
  RandomTaskSpecs random(kSeed);
  for (int i = 0; i < 5000; ++i) {
    const TaskSpec spec = random.Next();
    ASSERT_EQ(Validate(spec), std::nullopt) << "generator produced an invalid spec, iteration " << i;
    const std::string text = Emit(spec);
    const ParseResult parsed = Parse(text);
    ASSERT_EQ(parsed, ParseResult(spec)) << "seed " << kSeed << ", iteration " << i << ": " << text;
    ASSERT_EQ(Emit(std::get<TaskSpec>(parsed)), text) << "Emit is not canonical, iteration " << i;
  }
}

}  // namespace
}  // namespace rlbridge::taskspec
