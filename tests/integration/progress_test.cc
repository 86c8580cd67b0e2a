// The progress lines of runs (tools/cli/progress.h) on a test clock: the rate counts from the
// first step, not from the start (an rlglue proxy may wait long for its peer), the last line
// counts the episode that just ended, a short run still prints it, and the runs of a series
// (--runs) each get their own line with their own mean.
#include "tools/cli/progress.h"

#include <unistd.h>

#include <chrono>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <spdlog/sinks/ostream_sink.h>
#include <spdlog/spdlog.h>

namespace rlbridge::cli {
namespace {

using namespace std::chrono_literals;

class ProgressTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (isatty(STDERR_FILENO) == 1) GTEST_SKIP() << "stderr is a terminal: the display draws there instead of logging";
    previous_ = spdlog::default_logger();
    auto logger = std::make_shared<spdlog::logger>("", std::make_shared<spdlog::sinks::ostream_sink_mt>(log_));
    logger->set_pattern("%v");
    spdlog::set_default_logger(logger);
  }
  void TearDown() override {
    if (previous_) spdlog::set_default_logger(previous_);
  }
  std::vector<std::string> Lines() const {
    std::vector<std::string> lines;
    std::istringstream stream(log_.str());
    for (std::string line; std::getline(stream, line);) lines.push_back(line);
    return lines;
  }

  std::ostringstream log_;
  std::shared_ptr<spdlog::logger> previous_;
  ProgressDisplay::Clock::time_point now_{};
};

TEST_F(ProgressTest, TheRateLeavesOutTheWaitBeforeTheFirstStepAndTheLastLineCountsTheLastEpisode) {
  ProgressDisplay display(1, [this] { return now_; });
  now_ += 30s;  // a proxy waiting for its remote peer
  display.RunStepping(1);
  now_ += 1500ms;
  display.AddEpisode(1, 150, -1.0);  // due: 150 steps in 1.5 s
  now_ += 500ms;
  display.AddEpisode(1, 100, -3.0);  // not due yet
  display.Finish();

  EXPECT_THAT(Lines(), ::testing::ElementsAre("episodes 1, 100 steps/s, mean return of the last 1 episodes -1",
                                              "episodes 2, 200 steps/s, mean return of the last 2 episodes -2"));
}

TEST_F(ProgressTest, ARunShorterThanASecondStillPrintsItsLastLine) {
  ProgressDisplay display(1, [this] { return now_; });
  now_ += 30s;
  display.RunStepping(1);
  now_ += 200ms;
  display.AddEpisode(1, 5, 0.0);
  display.RunEnded(1, 0);
  display.Finish();
  EXPECT_THAT(Lines(), ::testing::ElementsAre("episodes 1, 25 steps/s, mean return of the last 1 episodes 0"));
}

// Run 1 has learnt (returns near 100) when run 2 starts from scratch (returns near -50): each line
// shows one run's own mean, never a pooled one that looks like a collapse.
TEST_F(ProgressTest, EachRunOfASeriesHasItsOwnLineWithItsOwnEpisodesRateAndMean) {
  ProgressDisplay display(2, [this] { return now_; });
  display.RunStepping(1);
  for (int e = 0; e < 3; ++e) display.AddEpisode(1, 100, 100.0);
  now_ += 500ms;
  display.RunStepping(2);
  display.AddEpisode(2, 10, -50.0);
  now_ += 500ms;
  display.AddEpisode(1, 100, 110.0);  // due: one line per running run
  EXPECT_THAT(Lines(), ::testing::ElementsAre("run 1: episodes 4, 400 steps/s, mean return of the last 4 episodes 102.5",
                                              "run 2: episodes 1, 20 steps/s, mean return of the last 1 episodes -50"));
  now_ += 250ms;
  display.AddEpisode(2, 40, -40.0);
  display.RunEnded(2, 0);  // a run's last line as it ends, under a second after its last
  now_ += 250ms;
  display.RunEnded(1, 50);
  display.Finish();  // both have printed their last lines
  EXPECT_THAT(Lines(), ::testing::ElementsAre("run 1: episodes 4, 400 steps/s, mean return of the last 4 episodes 102.5",
                                              "run 2: episodes 1, 20 steps/s, mean return of the last 1 episodes -50",
                                              "run 2: episodes 2, 160 steps/s, mean return of the last 2 episodes -45",
                                              "run 1: episodes 4, 100 steps/s, mean return of the last 4 episodes 102.5"));
}

TEST_F(ProgressTest, ARunOfASeriesShorterThanASecondPrintsItsLastLine) {
  ProgressDisplay display(3, [this] { return now_; });
  display.RunStepping(3);
  now_ += 100ms;
  display.AddEpisode(3, 7, 1.5);
  display.RunEnded(3, 3);
  display.Finish();
  EXPECT_THAT(Lines(), ::testing::ElementsAre("run 3: episodes 1, 100 steps/s, mean return of the last 1 episodes 1.5"));
}

}  // namespace
}  // namespace rlbridge::cli
