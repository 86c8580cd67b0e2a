// CurveBins against bins computed without it: a CSV written by data/make_curve_bins_expected.py
// (plain chunking in Python), and chunking done here for every length up to a few merges.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/reporting/curve_bins.h"

namespace rlbridge {
namespace {

double Series(int n) { return (37 * n % 101) - 50 + n / 4.0; }

TEST(CurveBins, HoldsTheBinsPlainChunkingGivesInTheCheckedInCsv) {
  CurveBins bins(64);
  for (int n = 1; n <= 5000; ++n) bins.Add(n, Series(n));
  std::ifstream csv(CURVE_BINS_EXPECTED_CSV);
  ASSERT_TRUE(csv) << CURVE_BINS_EXPECTED_CSV;
  std::string line;
  std::getline(csv, line);  // header
  std::size_t row = 0;
  for (; std::getline(csv, line); ++row) {
    std::istringstream cells(line);
    std::vector<double> v;
    for (std::string cell; std::getline(cells, cell, ',');) v.push_back(std::stod(cell));
    ASSERT_EQ(v.size(), 7u) << line;
    ASSERT_LT(row, bins.bins().size());
    const CurveBin& bin = bins.bins()[row];
    EXPECT_EQ(bin.first_x, v[0]) << "bin " << row;
    EXPECT_EQ(bin.last_x, v[1]) << "bin " << row;
    EXPECT_EQ(static_cast<double>(bin.count), v[2]) << "bin " << row;
    EXPECT_DOUBLE_EQ(bin.mean_x(), v[3]) << "bin " << row;
    EXPECT_DOUBLE_EQ(bin.mean_y(), v[4]) << "bin " << row;
    EXPECT_EQ(bin.min_y, v[5]) << "bin " << row;
    EXPECT_EQ(bin.max_y, v[6]) << "bin " << row;
  }
  EXPECT_EQ(row, bins.bins().size());
  EXPECT_EQ(bins.points_per_bin(), 128);
  EXPECT_EQ(bins.points(), 5000);
}

TEST(CurveBins, EveryPointIsInExactlyOneBinOfTheSmallestPowerOfTwoWidthThatFits) {
  constexpr std::size_t kMaxBins = 8;
  CurveBins bins(kMaxBins);
  for (int n = 1; n <= 300; ++n) {
    bins.Add(n, Series(n));
    std::int64_t k = 1;
    while ((n + k - 1) / k > static_cast<std::int64_t>(kMaxBins)) k *= 2;
    ASSERT_EQ(bins.points_per_bin(), k) << "after " << n << " points";
    ASSERT_EQ(bins.bins().size(), static_cast<std::size_t>((n + k - 1) / k)) << "after " << n << " points";
    for (std::size_t j = 0; j < bins.bins().size(); ++j) {
      const CurveBin& bin = bins.bins()[j];
      const int first = static_cast<int>(j * k) + 1, last = std::min<int>(n, static_cast<int>((j + 1) * k));
      double sum = 0, low = INFINITY, high = -INFINITY;
      for (int m = first; m <= last; ++m) {
        sum += Series(m);
        low = std::min(low, Series(m));
        high = std::max(high, Series(m));
      }
      ASSERT_EQ(bin.first_x, first);
      ASSERT_EQ(bin.last_x, last);
      ASSERT_EQ(bin.count, last - first + 1);
      ASSERT_DOUBLE_EQ(bin.sum_y, sum);
      ASSERT_EQ(bin.min_y, low);
      ASSERT_EQ(bin.max_y, high);
    }
  }
}

TEST(CurveBins, AFixedStartingWidthIsKeptUntilTheBinsRunOut) {
  CurveBins bins(100, 10);
  for (int n = 1; n <= 95; ++n) bins.Add(n, n);
  ASSERT_EQ(bins.bins().size(), 10u);
  EXPECT_EQ(bins.points_per_bin(), 10);
  EXPECT_EQ(bins.bins()[9].count, 5);
  EXPECT_DOUBLE_EQ(bins.bins()[0].mean_y(), 5.5);
}

TEST(CurveBins, AnOddOrZeroBinLimitIsRoundedUpToAnEvenOne) {
  EXPECT_EQ(CurveBins(0).max_bins(), 2u);
  EXPECT_EQ(CurveBins(7).max_bins(), 8u);
}

}  // namespace
}  // namespace rlbridge
