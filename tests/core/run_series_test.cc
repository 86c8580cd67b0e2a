// Several seeded runs of q-learning on the grid through RunSeries: file names, reproducibility,
// seeds per run, and a stop request leaving whole rows.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "core/reporting/report_spec.h"
#include "core/runs/aggregate.h"
#include "core/runs/run_series.h"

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

class RunSeriesTest : public ::testing::Test {
 protected:
  void SetUp() override {
    directory_ = std::filesystem::temp_directory_path() /
                 ("rlbridge-series-" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    std::filesystem::remove_all(directory_);
    std::filesystem::create_directories(directory_);
  }
  void TearDown() override { std::filesystem::remove_all(directory_); }

  SeriesPlan Plan(const std::string& folder, int runs, std::uint64_t seed, int episodes = 30) {
    std::filesystem::create_directories(directory_ / folder);
    return {"q-learning",
            "grid",
            {{"experiment.episodes", std::to_string(episodes)}},
            seed,
            runs,
            0,
            {ParseReportSpec("file=" + (directory_ / folder / "r.csv").string() +
                             ",every=episode,columns=episode;episode_return;agent.td:mean")}};
  }

  std::filesystem::path directory_;
};

TEST_F(RunSeriesTest, SeveralRunsWritePerRunFilesAndBothAggregates) {
  const SeriesOutcome outcome = RunSeries(Plan("a", 3, 11)).Run();
  EXPECT_FALSE(outcome.stopped);
  EXPECT_EQ(outcome.FirstError(), "");
  EXPECT_THAT(outcome.files, ElementsAre(directory_ / "a/r-1.csv", directory_ / "a/r-2.csv", directory_ / "a/r-3.csv",
                                         directory_ / "a/r-aggregate.csv", directory_ / "a/r-aggregate.tex"));
  const CsvTable aggregate = ReadCsvTable(directory_ / "a/r-aggregate.csv");
  EXPECT_EQ(aggregate.rows.size(), 30u);
  EXPECT_EQ(aggregate.rows[0][0], 3.0) << "n = 3 runs";
}

TEST_F(RunSeriesTest, EachRunHasItsOwnSeedAndItsOwnResults) {
  const SeriesOutcome outcome = RunSeries(Plan("a", 2, 11)).Run();
  ASSERT_EQ(outcome.runs.size(), 2u);
  EXPECT_EQ(outcome.runs[0].seed, 11u);
  EXPECT_EQ(outcome.runs[1].seed, 12u);
  EXPECT_NE(ReadAll(directory_ / "a/r-1.csv"), ReadAll(directory_ / "a/r-2.csv"));
}

TEST_F(RunSeriesTest, TheSameSeedGivesByteIdenticalFiles) {
  RunSeries(Plan("a", 2, 5)).Run();
  RunSeries(Plan("b", 2, 5)).Run();
  for (const char* name : {"r-1.csv", "r-2.csv", "r-aggregate.csv", "r-aggregate.tex"})
    EXPECT_EQ(ReadAll(directory_ / "a" / name), ReadAll(directory_ / "b" / name)) << name;
  EXPECT_FALSE(ReadAll(directory_ / "a/r-1.csv").empty());
}

TEST_F(RunSeriesTest, RunKOfASeriesIsTheSingleRunWithSeedMasterPlusKMinusOne) {
  RunSeries(Plan("series", 2, 40)).Run();
  RunSeries(Plan("single", 1, 41)).Run();
  EXPECT_EQ(ReadAll(directory_ / "series/r-2.csv"), ReadAll(directory_ / "single/r.csv"));
  EXPECT_FALSE(std::filesystem::exists(directory_ / "single/r-aggregate.csv")) << "one run, no aggregate";
}

TEST_F(RunSeriesTest, AStopRequestEndsTheRunWithWholeRowsAndStartsNoFurtherRun) {
  SeriesPlan plan = Plan("a", 3, 1, /*episodes=*/0);  // unlimited: only the stop ends it
  plan.threads = 1;
  std::atomic<int> polls{0};
  const SeriesOutcome outcome = RunSeries(std::move(plan)).Run([&] { return ++polls > 5000; });
  EXPECT_TRUE(outcome.stopped);
  ASSERT_EQ(outcome.runs.size(), 1u);
  EXPECT_EQ(outcome.runs[0].result.outcome, RunResult::Outcome::kStopped);
  EXPECT_FALSE(std::filesystem::exists(directory_ / "a/r-2.csv"));
  const std::string text = ReadAll(directory_ / "a/r-1.csv");
  ASSERT_FALSE(text.empty());
  EXPECT_EQ(text.back(), '\n');
  const CsvTable table = ReadCsvTable(directory_ / "a/r-1.csv");  // throws on a partial row
  EXPECT_GE(table.rows.size(), 1u);
  EXPECT_EQ(ReadCsvTable(directory_ / "a/r-aggregate.csv").rows.size(), table.rows.size());
}

TEST_F(RunSeriesTest, AnUnknownColumnFailsBeforeAnyRunStarts) {
  SeriesPlan plan = Plan("a", 2, 1);
  plan.reports = {ParseReportSpec("file=" + (directory_ / "a/x.csv").string() + ",columns=agent.td_error")};
  EXPECT_THAT([&] { RunSeries series(std::move(plan)); },
              ::testing::ThrowsMessage<ReportSpecError>(HasSubstr("agent q-learning reports no value 'td_error'")));
  EXPECT_FALSE(std::filesystem::exists(directory_ / "a/x-1.csv"));
}

TEST_F(RunSeriesTest, TwoReportsIntoOneFileAreRejected) {
  SeriesPlan plan = Plan("a", 1, 1);
  plan.reports.push_back(plan.reports.front());
  EXPECT_THROW(RunSeries series(std::move(plan)), ReportSpecError);
}

}  // namespace
}  // namespace rlbridge
