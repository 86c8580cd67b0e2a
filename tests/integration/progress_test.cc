// The progress line of long runs (tools/cli/progress.h) on a test clock: the rate counts from the
// first step, not from the start (an rlglue proxy may wait long for its peer), and the last line
// counts the episode that just ended.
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
  display.RunStepping();
  now_ += 1500ms;
  display.AddEpisode(150, -1.0);  // due: 150 steps in 1.5 s
  now_ += 500ms;
  display.AddEpisode(100, -3.0);  // not due yet
  display.Finish();

  EXPECT_THAT(Lines(), ::testing::ElementsAre("episodes 1, 100 steps/s, mean return of the last 1 episodes -1",
                                              "episodes 2, 200 steps/s, mean return of the last 2 episodes -2"));
}

TEST_F(ProgressTest, ARunShorterThanASecondPrintsNothing) {
  ProgressDisplay display(1, [this] { return now_; });
  now_ += 30s;
  display.RunStepping();
  now_ += 200ms;
  display.AddEpisode(5, 0.0);
  display.Finish();
  EXPECT_THAT(Lines(), ::testing::IsEmpty());
}

}  // namespace
}  // namespace rlbridge::cli
