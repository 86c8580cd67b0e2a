#include "core/rng.h"

#include <gtest/gtest.h>

#include "tests/core/scripted_rng.h"

namespace rlbridge {
namespace {

std::vector<double> Draw(Rng& rng, int count) {
  std::vector<double> values;
  for (int i = 0; i < count; ++i) values.push_back(rng.NextDouble());
  return values;
}

TEST(RngTest, SameSeedAndStreamGiveTheSameSequence) {
  SeededRng a(42, "agent"), b(42, "agent");
  EXPECT_EQ(Draw(a, 100), Draw(b, 100));
}

TEST(RngTest, StreamsOfOneSeedDiffer) {
  SeededRng agent(42, "agent"), environment(42, "environment");
  EXPECT_NE(Draw(agent, 10), Draw(environment, 10));
}

TEST(RngTest, SeedsDifferInTheirHighHalf) {
  SeededRng low(1, "agent"), high(1 + (std::uint64_t{1} << 32), "agent");
  EXPECT_NE(Draw(low, 10), Draw(high, 10));
}

TEST(RngTest, FirstDrawIsPinnedSoStreamsStayStableAcrossReleases) {
  // mt19937_64 and seed_seq are specified by the standard, so this value is the same everywhere.
  // Changing the seeding scheme changes every seeded run; update this only on purpose.
  SeededRng rng(0, "agent");
  EXPECT_EQ(rng.NextDouble(), 0.98402632080120367);
  EXPECT_EQ(rng.NextDouble(), 0.83339933942943334);
}

TEST(RngTest, DoublesStayInUnitInterval) {
  SeededRng rng(7, "x");
  for (double u : Draw(rng, 10000)) {
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
  }
}

TEST(RngTest, NextIntIsFloorOfUTimesN) {
  testing::GoldenRatioRng rng;
  // u1 = 0.618..., u2 = 0.236..., u3 = 0.854...
  EXPECT_EQ(rng.NextInt(7), 4);
  EXPECT_EQ(rng.NextInt(10), 2);
  EXPECT_EQ(rng.NextInt(4), 3);
}

TEST(RngTest, NextIntCoversTheWholeRange) {
  SeededRng rng(3, "ints");
  std::vector<int> counts(5);
  for (int i = 0; i < 5000; ++i) ++counts.at(rng.NextInt(5));
  for (int count : counts) EXPECT_GT(count, 800);
}

TEST(RngTest, NextIntRejectsAnEmptyRange) {
  SeededRng rng(3, "ints");
  EXPECT_THROW(rng.NextInt(0), std::invalid_argument);
}

}  // namespace
}  // namespace rlbridge
