// Multiple runs: seeds and file names per run, the thread pool, the Student-t quantile, and the
// aggregate's numbers (against hand-computed means, deviations and intervals) as CSV and LaTeX.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <numbers>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/runs/aggregate.h"
#include "core/runs/parallel_runs.h"
#include "core/runs/run_files.h"
#include "core/runs/student_t.h"

namespace rlbridge {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

std::string ReadAll(const std::filesystem::path& path) {
  std::ifstream file(path, std::ios::binary);
  std::stringstream text;
  text << file.rdbuf();
  return text.str();
}

class TempDirectory : public ::testing::Test {
 protected:
  void SetUp() override {
    directory_ = std::filesystem::temp_directory_path() /
                 ("rlbridge-runs-" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    std::filesystem::remove_all(directory_);
    std::filesystem::create_directories(directory_);
  }
  void TearDown() override { std::filesystem::remove_all(directory_); }
  std::filesystem::path Write(const std::string& name, const std::string& text) {
    std::ofstream(directory_ / name, std::ios::binary) << text;
    return directory_ / name;
  }
  std::filesystem::path directory_;
};

// --- seeds and names ----------------------------------------------------------------------------

TEST(RunFiles, RunKUsesMasterSeedPlusKMinusOne) {
  EXPECT_EQ(RunSeed(7, 1), 7u);
  EXPECT_EQ(RunSeed(7, 2), 8u);
  EXPECT_EQ(RunSeed(~std::uint64_t{0}, 2), 0u) << "wraps modulo 2^64";
  std::set<std::uint64_t> seeds;
  for (int run = 1; run <= 100; ++run) seeds.insert(RunSeed(123, run));
  EXPECT_EQ(seeds.size(), 100u) << "every run of a series has its own seed";
}

TEST(RunFiles, PerRunAndAggregateNamesKeepTheFolderAndExtension) {
  EXPECT_EQ(PerRunPath("out/returns.csv", 3), std::filesystem::path("out/returns-3.csv"));
  EXPECT_EQ(PerRunPath("returns", 12), std::filesystem::path("returns-12"));
  EXPECT_EQ(AggregatePath("out/returns.csv", ".csv"), std::filesystem::path("out/returns-aggregate.csv"));
  EXPECT_EQ(AggregatePath("out/returns.csv", ".tex"), std::filesystem::path("out/returns-aggregate.tex"));
}

// --- thread pool --------------------------------------------------------------------------------

TEST(RunInParallel, RunsEveryIndexExactlyOnce) {
  std::mutex mutex;
  std::multiset<int> seen;
  RunInParallel(10, 3, [&](int run) {
    std::lock_guard lock(mutex);
    seen.insert(run);
  });
  EXPECT_THAT(seen, ElementsAre(1, 2, 3, 4, 5, 6, 7, 8, 9, 10));
}

TEST(RunInParallel, MoreThreadsThanRunsIsFine) {
  std::atomic<int> calls{0};
  RunInParallel(2, 16, [&](int) { ++calls; });
  EXPECT_EQ(calls, 2);
}

TEST(RunInParallel, RethrowsTheLowestFailingRunAfterAllFinished) {
  std::atomic<int> finished{0};
  try {
    RunInParallel(6, 2, [&](int run) {
      ++finished;
      if (run == 5 || run == 3) throw std::runtime_error("run " + std::to_string(run));
    });
    ADD_FAILURE() << "nothing thrown";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "run 3");
  }
  EXPECT_EQ(finished, 6) << "a failing run does not cancel the others";
}

TEST(RunInParallel, DefaultThreadsIsAtMostTheRunCountAndAtLeastOne) {
  EXPECT_EQ(DefaultRunThreads(1), 1);
  EXPECT_GE(DefaultRunThreads(64), 1);
  EXPECT_LE(DefaultRunThreads(2), 2);
}

// --- Student's t --------------------------------------------------------------------------------

TEST(StudentT, MatchesTheClosedFormsForOneTwoAndFourDegreesOfFreedom) {
  const double p = 0.975;
  EXPECT_NEAR(StudentTQuantile(p, 1), std::tan(std::numbers::pi * (p - 0.5)), 1e-9);       // 12.7062...
  EXPECT_NEAR(StudentTQuantile(p, 2), (2 * p - 1) / std::sqrt(2 * p * (1 - p)), 1e-9);     // 4.3027...
  const double a = 4 * p * (1 - p);
  const double q = std::cos(std::acos(std::sqrt(a)) / 3) / std::sqrt(a);
  EXPECT_NEAR(StudentTQuantile(p, 4), 2 * std::sqrt(q - 1), 1e-9);                          // 2.7764...
}

TEST(StudentT, MatchesTablesAndTendsToTheNormalQuantile) {
  EXPECT_NEAR(StudentTQuantile(0.975, 10), 2.228138852, 1e-8);
  EXPECT_NEAR(StudentTQuantile(0.975, 30), 2.042272456, 1e-8);
  EXPECT_NEAR(StudentTQuantile(0.975, 1e7), 1.959963985, 1e-6);
  EXPECT_NEAR(StudentTQuantile(0.025, 3), -StudentTQuantile(0.975, 3), 1e-12);
  EXPECT_NEAR(StudentTQuantile(0.5, 5), 0, 1e-12);
}

TEST(StudentT, RejectsProbabilitiesOutsideTheOpenUnitInterval) {
  EXPECT_THROW(StudentTQuantile(1, 3), std::invalid_argument);
  EXPECT_THROW(StudentTQuantile(0.9, 0), std::invalid_argument);
}

// --- statistics ---------------------------------------------------------------------------------

TEST(Summarize, MeanSampleDeviationAndHalfWidthByHand) {
  const std::vector<double> samples{10, 14, 12};  // mean 12, squares 4 + 4 + 0 = 8, s = sqrt(8 / 2) = 2
  const Summary summary = Summarize(samples);
  EXPECT_EQ(summary.count, 3);
  EXPECT_DOUBLE_EQ(*summary.mean, 12);
  EXPECT_DOUBLE_EQ(*summary.standard_deviation, 2);
  EXPECT_NEAR(*summary.confidence_half_width, 4.302652729749462 * 2 / std::sqrt(3.0), 1e-9);
}

TEST(Summarize, OneSampleHasAMeanButNoSpread) {
  const std::vector<double> samples{5};
  const Summary summary = Summarize(samples);
  EXPECT_EQ(summary.mean, 5.0);
  EXPECT_EQ(summary.standard_deviation, std::nullopt);
  EXPECT_EQ(summary.confidence_half_width, std::nullopt);
}

// --- aggregating report files -------------------------------------------------------------------

TEST_F(TempDirectory, ReadsReportFilesWithEmptyCellsAsAbsent) {
  const CsvTable table = ReadCsvTable(Write("r.csv", "episode,x\n1,2.5\n2,\n"));
  EXPECT_THAT(table.columns, ElementsAre("episode", "x"));
  ASSERT_EQ(table.rows.size(), 2u);
  EXPECT_THAT(table.rows[0], ElementsAre(1.0, 2.5));
  EXPECT_THAT(table.rows[1], ElementsAre(2.0, std::nullopt));
}

TEST_F(TempDirectory, MalformedFilesNameFileAndLine) {
  const auto bad_cell = Write("a.csv", "episode,x\n1,2\n2,abc\n");
  EXPECT_THAT([&] { ReadCsvTable(bad_cell); },
              ::testing::ThrowsMessage<AggregateError>(HasSubstr("a.csv:3: 'abc' is not a number")));
  const auto short_row = Write("b.csv", "episode,x\n1\n");
  EXPECT_THAT([&] { ReadCsvTable(short_row); },
              ::testing::ThrowsMessage<AggregateError>(HasSubstr("b.csv:2: 1 cells, the header has 2")));
}

TEST(AggregateTables, AlignsRowsByIndexAndCountsOnlyRunsThatHaveTheRow) {
  const std::vector<CsvTable> runs{
      {{"episode", "r"}, {{1, 10}, {2, 20}, {3, 5}}},
      {{"episode", "r"}, {{1, 14}, {2, std::nullopt}, {3, 7}}},
      {{"episode", "r"}, {{1, 12}}},  // a run cut short after one row
  };
  const Aggregate aggregate = AggregateTables(runs);
  ASSERT_EQ(aggregate.rows.size(), 3u);
  EXPECT_EQ(aggregate.rows[0].runs, 3);
  EXPECT_EQ(aggregate.rows[1].runs, 2);
  EXPECT_EQ(aggregate.rows[2].runs, 2);
  EXPECT_EQ(aggregate.rows[0].columns[0].mean, 1.0);
  EXPECT_EQ(aggregate.rows[0].columns[0].standard_deviation, 0.0);
  EXPECT_DOUBLE_EQ(*aggregate.rows[0].columns[1].mean, 12);
  EXPECT_EQ(aggregate.rows[1].columns[1].count, 1) << "the empty cell is left out";
  EXPECT_EQ(aggregate.rows[1].columns[1].mean, 20.0);
  // {5, 7}: mean 6, s = sqrt(2), half-width t(0.975, 1) * sqrt(2) / sqrt(2) = t(0.975, 1).
  EXPECT_DOUBLE_EQ(*aggregate.rows[2].columns[1].mean, 6);
  EXPECT_DOUBLE_EQ(*aggregate.rows[2].columns[1].standard_deviation, std::sqrt(2.0));
  EXPECT_NEAR(*aggregate.rows[2].columns[1].confidence_half_width, 12.706204736174696, 1e-8);
}

TEST(AggregateTables, RefusesRunsWithDifferentColumns) {
  const std::vector<CsvTable> runs{{{"episode", "r"}, {}}, {{"episode", "s"}, {}}};
  EXPECT_THAT([&] { AggregateTables(runs); },
              ::testing::ThrowsMessage<AggregateError>(HasSubstr("run 2 has different columns from run 1")));
}

TEST_F(TempDirectory, AggregateCsvHasMeanStdAndCiPerColumnAndNPerRow) {
  const std::vector<CsvTable> runs{{{"episode", "r"}, {{1, 5}, {2, 1}}}, {{"episode", "r"}, {{1, 7}}}};
  WriteAggregateCsv(AggregateTables(runs), directory_ / "a.csv");
  std::istringstream text(ReadAll(directory_ / "a.csv"));
  std::vector<std::string> lines;
  for (std::string line; std::getline(text, line);) lines.push_back(line);
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[0], "n,mean(episode),std(episode),ci95(episode),mean(r),std(r),ci95(r)");
  // {5, 7}: mean 6, s = sqrt(2) (shortest spelling), half-width t(0.975, 1) = 12.7062...
  const std::string prefix = "2,1,0,0,6,1.4142135623730951,";
  ASSERT_EQ(lines[1].substr(0, prefix.size()), prefix);
  EXPECT_NEAR(std::stod(lines[1].substr(prefix.size())), 12.706204736174696, 1e-8);
  EXPECT_EQ(lines[2], "1,2,,,1,,") << "one run has row 2: a mean, no spread";
}

TEST_F(TempDirectory, LatexTableEscapesHeadersAndShowsMeanPlusMinusHalfWidth) {
  const std::vector<CsvTable> runs{{{"episode", "episode_return"}, {{1, 0.5}, {2, 1}}},
                                   {{"episode", "episode_return"}, {{1, 0.5}, {2, 3}}}};
  WriteAggregateLatex(AggregateTables(runs), directory_ / "a.tex");
  // Row 2: mean 2, half-width 12.706 -> two significant digits "13", the mean to the same place.
  EXPECT_EQ(ReadAll(directory_ / "a.tex"),
            "% Generated by rlbridge run; needs \\usepackage{booktabs}.\n"
            "\\begin{table}[ht]\n"
            "  \\centering\n"
            "  \\begin{tabular}{rr}\n"
            "    \\toprule\n"
            "    episode & episode\\_return \\\\\n"
            "    \\midrule\n"
            "    1 & 0.5 \\\\\n"
            "    2 & 2 $\\pm$ 13 \\\\\n"
            "    \\bottomrule\n"
            "  \\end{tabular}\n"
            "  \\caption{Mean $\\pm$ half-width of the 95\\,\\% confidence interval over 2 runs (Student's $t$, "
            "$n-1$ degrees of freedom).}\n"
            "\\end{table}\n");
}

TEST_F(TempDirectory, LatexTableAddsAnNColumnWhenRowsHaveDifferentRunCounts) {
  const std::vector<CsvTable> runs{{{"x"}, {{1}, {5}}}, {{"x"}, {{2}}}, {{"x"}, {{3}}}};
  WriteAggregateLatex(AggregateTables(runs), directory_ / "a.tex");
  const std::string tex = ReadAll(directory_ / "a.tex");
  EXPECT_THAT(tex, HasSubstr("\\begin{tabular}{rr}"));
  EXPECT_THAT(tex, HasSubstr("    $n$ & x \\\\\n"));
  // {1, 2, 3}: mean 2, s = 1, half-width 4.3027 / sqrt(3) = 2.484 -> "2.5", the mean to one decimal.
  EXPECT_THAT(tex, HasSubstr("    3 & 2.0 $\\pm$ 2.5 \\\\\n"));
  EXPECT_THAT(tex, HasSubstr("    1 & 5 \\\\\n"));
  EXPECT_THAT(tex, HasSubstr("over $n$ runs per row"));
}

}  // namespace
}  // namespace rlbridge
