// `rlbridge run --plot` and `rlbridge plot` end to end: the built binary (RLBRIDGE_BINARY) runs a
// real experiment and draws through the real gnuplot; judged by exit codes and the files left.
#include <sys/wait.h>

#include <chrono>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/net/support/child_process.h"
#include "tests/plot/plot_test_files.h"

namespace rlbridge::plot {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;
using ::testing::StartsWith;

constexpr std::chrono::milliseconds kDeadline{60'000};

class PlotCliTest : public testing::PlotFilesTest {
 protected:
  // Runs `rlbridge args...` to its end; returns its exit code.
  static int Rlbridge(const std::vector<std::string>& args) {
    std::vector<std::string> argv{RLBRIDGE_BINARY};
    argv.insert(argv.end(), args.begin(), args.end());
    rlbridge::testing::ChildProcess process(argv);
    process.ForwardStdoutToStderr();
    const auto status = process.WaitForExit(kDeadline);
    if (!status) {
      ADD_FAILURE() << "rlbridge did not finish";
      return -1;
    }
    return WIFEXITED(*status) ? WEXITSTATUS(*status) : 128 + WTERMSIG(*status);
  }

  std::vector<std::string> GridRun(const std::string& agent, const std::string& folder,
                                   const std::vector<std::string>& more = {}) const {
    std::vector<std::string> args{"run",     "--env",  "grid", "--agent", agent, "--episodes",
                                  "30",      "--seed", "1",    "--out",   (folder_ / folder).string()};
    args.insert(args.end(), more.begin(), more.end());
    return args;
  }
};

TEST_F(PlotCliTest, RunPlotDrawsTheReportBesideIt) {
  ASSERT_EQ(Rlbridge(GridRun("q-learning", "one", {"--plot"})), 0);
  const std::string svg = Read(folder_ / "one/episodes.svg");
  EXPECT_THAT(svg, StartsWith("<?xml"));
  EXPECT_THAT(svg, HasSubstr("<text>q-learning</text>"));  // the agent names the curve
  EXPECT_THAT(svg, Not(HasSubstr("fill-opacity")));  // one run: no band
}

TEST_F(PlotCliTest, RunPlotWithRunsDrawsTheAggregateWithItsBand) {
  ASSERT_EQ(Rlbridge(GridRun("q-learning", "runs", {"--runs", "3", "--plot"})), 0);
  const std::string svg = Read(folder_ / "runs/episodes-aggregate.svg");
  EXPECT_THAT(svg, HasSubstr("<text>q-learning</text>"));
  EXPECT_THAT(svg, HasSubstr("fill-opacity"));
  EXPECT_THAT(svg, HasSubstr("mean episode_return ± 95 % CI"));
  EXPECT_FALSE(std::filesystem::exists(folder_ / "runs/episodes-1.svg"));
}

TEST_F(PlotCliTest, RunPlotPassesOverReportsOfOtherValues) {
  ASSERT_EQ(Rlbridge(GridRun("q-learning", "mixed",
                             {"--plot", "--report", "file=steps.csv,every=100-steps,columns=total_steps;reward:mean",
                              "--report", "file=episodes.csv"})),
            0);
  EXPECT_TRUE(std::filesystem::exists(folder_ / "mixed/episodes.svg"));
  EXPECT_FALSE(std::filesystem::exists(folder_ / "mixed/steps.svg"));
}

TEST_F(PlotCliTest, PlotComparesTwoAgentsAsLabelledCurves) {
  ASSERT_EQ(Rlbridge(GridRun("q-learning", "q", {"--runs", "2"})), 0);
  ASSERT_EQ(Rlbridge(GridRun("sarsa", "sarsa", {"--runs", "2"})), 0);
  const auto output = folder_ / "compare.svg";
  ASSERT_EQ(Rlbridge({"plot", (folder_ / "q/episodes-aggregate.csv").string(),
                      (folder_ / "sarsa/episodes-aggregate.csv").string(), "--label", "Q-learning", "--label", "SARSA",
                      "--smooth", "5", "--smooth-align", "centred", "-o", output.string()}),
            0);
  const std::string svg = Read(output);
  EXPECT_THAT(svg, HasSubstr("<text>Q-learning</text>"));
  EXPECT_THAT(svg, HasSubstr("<text>SARSA</text>"));
  EXPECT_THAT(svg, HasSubstr("<text>centred average of 5</text>"));
}

TEST_F(PlotCliTest, PlotRefusesBadInputWithExitOneAndWritesNothing) {
  const auto report = Write("episodes.csv", testing::kReport).string();
  EXPECT_EQ(Rlbridge({"plot", (folder_ / "absent.csv").string(), "-o", (folder_ / "a.svg").string()}), 1);
  EXPECT_EQ(Rlbridge({"plot", report, "--y", "nope", "-o", (folder_ / "b.svg").string()}), 1);
  EXPECT_EQ(Rlbridge({"plot", report, "-o", (folder_ / "c.gif").string()}), 1);
  EXPECT_EQ(Rlbridge({"plot", report, "--label", "a", "--label", "b", "-o", (folder_ / "d.svg").string()}), 1);
  for (const char* name : {"a.svg", "b.svg", "c.gif", "d.svg"}) EXPECT_FALSE(std::filesystem::exists(folder_ / name));
}

TEST_F(PlotCliTest, PlotReplacesAnExistingFigureOnlyWithOverwrite) {
  const auto report = Write("episodes.csv", testing::kReport).string();
  const auto output = Write("fig.svg", "mine").string();
  EXPECT_EQ(Rlbridge({"plot", report, "-o", output}), 1);
  EXPECT_EQ(Read(output), "mine");
  EXPECT_EQ(Rlbridge({"plot", report, "--xlabel", "episode", "--ylabel", "return", "--legend", "top-left",
                      "--band-alpha", "0.3", "--bin", "2", "--max-points", "100", "--overwrite", "-o", output}),
            0);
  EXPECT_THAT(Read(output), HasSubstr("<svg"));
}

}  // namespace
}  // namespace rlbridge::plot
