// `rlbridge experiment` as a user runs it against a real core with served components: stopped by
// Ctrl-C or SIGTERM it ends between episodes with whole rows and 130 / 143, and a rerun in the same
// folder writes a new folder and leaves the first run's report as it was.
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/net/support/child_process.h"
#include "tests/net/support/core_process.h"

namespace rlbridge::testing {
namespace {

namespace fs = std::filesystem;
constexpr std::chrono::seconds kWait{60};  // bounds a hung process only

std::string ReadAll(const fs::path& path) {
  std::ifstream file(path, std::ios::binary);
  std::stringstream text;
  text << file.rdbuf();
  return text.str();
}

std::vector<fs::path> ExperimentFolders(const fs::path& cwd) {
  std::vector<fs::path> folders;
  if (fs::exists(cwd / "runs"))
    for (const auto& entry : fs::directory_iterator(cwd / "runs")) folders.push_back(entry.path());
  std::sort(folders.begin(), folders.end());
  return folders;
}

class ExperimentProcessTest : public ::testing::Test {
 protected:
  void SetUp() override {
    cwd_ = fs::path(::testing::TempDir()) /
           ("rlbridge-experiment-" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(cwd_);
    fs::create_directories(cwd_);
    const std::string port = std::to_string(core_.port());
    environment_.emplace(std::vector<std::string>{RlbridgeBinary(), "serve-env", "grid", "--port", port, "--forever"});
    agent_.emplace(std::vector<std::string>{RlbridgeBinary(), "serve-agent", "q-learning", "--port", port, "--forever"});
  }
  void TearDown() override { fs::remove_all(cwd_); }

  // `rlbridge experiment --port P args...` started in the test's folder; stdout on the pipe.
  ChildProcess Experiment(const std::vector<std::string>& args) {
    std::vector<std::string> argv{"/bin/sh", "-c", "cd \"$0\" && exec \"$@\"", cwd_.string(), RlbridgeBinary(),
                                  "experiment", "--port", std::to_string(core_.port())};
    argv.insert(argv.end(), args.begin(), args.end());
    return ChildProcess(argv);
  }

  // Starts an unlimited experiment, waits for its third episode line, sends `signal_number`.
  std::optional<int> StopAfterThreeEpisodes(int signal_number) {
    ChildProcess experiment = Experiment({"--episodes", "0"});
    const auto third = experiment.WaitForLineStartingWith("episode 3:", kWait);
    EXPECT_TRUE(third.has_value()) << "the experiment printed no third episode";
    experiment.Signal(signal_number);
    experiment.ForwardStdoutToStderr();
    return experiment.WaitForExit(kWait);
  }

  fs::path cwd_;
  CoreProcess core_;
  std::optional<ChildProcess> environment_, agent_;
};

void ExpectWholeRows(const std::string& text) {
  ASSERT_FALSE(text.empty());
  EXPECT_EQ(text.back(), '\n') << "the last row is cut";
  std::istringstream lines(text);
  std::string line;
  std::getline(lines, line);
  EXPECT_EQ(line, "episode,episode_length,episode_return");
  int rows = 0;
  while (std::getline(lines, line)) {
    ++rows;
    EXPECT_EQ(std::count(line.begin(), line.end(), ','), 2) << line;
  }
  EXPECT_GE(rows, 3);
}

TEST_F(ExperimentProcessTest, CtrlCStopsBetweenEpisodesExits130AndARerunKeepsTheFirstReport) {
  const std::optional<int> status = StopAfterThreeEpisodes(SIGINT);
  ASSERT_TRUE(status && WIFEXITED(*status)) << (status ? DescribeWaitStatus(*status) : "still running");
  EXPECT_EQ(WEXITSTATUS(*status), 130);
  const auto folders = ExperimentFolders(cwd_);
  ASSERT_EQ(folders.size(), 1u);
  const std::string first = ReadAll(folders[0] / "episodes.csv");
  ExpectWholeRows(first);

  ChildProcess rerun = Experiment({"--episodes", "2"});
  rerun.ForwardStdoutToStderr();
  const std::optional<int> rerun_status = rerun.WaitForExit(kWait);
  ASSERT_TRUE(rerun_status && WIFEXITED(*rerun_status) && WEXITSTATUS(*rerun_status) == 0)
      << (rerun_status ? DescribeWaitStatus(*rerun_status) : "still running");
  const auto after = ExperimentFolders(cwd_);
  ASSERT_EQ(after.size(), 2u) << "the rerun has a folder of its own";
  EXPECT_EQ(ReadAll(folders[0] / "episodes.csv"), first) << "the first run's rows are untouched";

  ChildProcess into_the_first = Experiment({"--episodes", "2", "--out", folders[0].string()});
  into_the_first.ForwardStdoutToStderr();
  const std::optional<int> refused = into_the_first.WaitForExit(kWait);
  ASSERT_TRUE(refused && WIFEXITED(*refused));
  EXPECT_EQ(WEXITSTATUS(*refused), 2) << "refused without --overwrite";
  EXPECT_EQ(ReadAll(folders[0] / "episodes.csv"), first);
}

TEST_F(ExperimentProcessTest, SigtermStopsTheSameWayAndExits143) {
  const std::optional<int> status = StopAfterThreeEpisodes(SIGTERM);
  ASSERT_TRUE(status && WIFEXITED(*status)) << (status ? DescribeWaitStatus(*status) : "still running");
  EXPECT_EQ(WEXITSTATUS(*status), 143);
  const auto folders = ExperimentFolders(cwd_);
  ASSERT_EQ(folders.size(), 1u);
  ExpectWholeRows(ReadAll(folders[0] / "episodes.csv"));
}

}  // namespace

TEST_F(ExperimentProcessTest, TotalStepsEndsTheRunAsInRunCuttingTheLastEpisode) {
  ChildProcess experiment = Experiment({"--episodes", "0", "--max-steps", "3", "--total-steps", "7", "--out", "."});
  experiment.ForwardStdoutToStderr();
  const std::optional<int> status = experiment.WaitForExit(kWait);
  ASSERT_TRUE(status && WIFEXITED(*status) && WEXITSTATUS(*status) == 0)
      << (status ? DescribeWaitStatus(*status) : "still running");
  std::istringstream lines(ReadAll(cwd_ / "episodes.csv"));
  std::string line;
  std::getline(lines, line);
  int total = 0;
  while (std::getline(lines, line)) {
    const int length = std::stoi(line.substr(line.find(',') + 1));
    EXPECT_LE(length, 3) << line;
    total += length;
  }
  EXPECT_EQ(total, 7);
}

// A core that accepts the experiment and then never answers (a session stuck on its agent, the
// core_syscalls.sh hang): SIGTERM must still end the experiment, not wait for a reply forever.
TEST(ExperimentProcessStuckCoreTest, SigtermEndsAnExperimentWaitingForAReplyThatNeverComes) {
  const int listener = ::socket(AF_INET, SOCK_STREAM, 0);
  ASSERT_GE(listener, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  address.sin_port = 0;
  ASSERT_EQ(::bind(listener, reinterpret_cast<sockaddr*>(&address), sizeof address), 0);
  ASSERT_EQ(::listen(listener, 1), 0);
  socklen_t length = sizeof address;
  ASSERT_EQ(::getsockname(listener, reinterpret_cast<sockaddr*>(&address), &length), 0);
  const fs::path out = fs::path(::testing::TempDir()) / "rlbridge-experiment-stuck-core";
  fs::remove_all(out);

  ChildProcess experiment({RlbridgeBinary(), "experiment", "--port", std::to_string(ntohs(address.sin_port)),
                           "--out", out.string()});
  // Readiness: the handshake (8 bytes) and kRLInit (8 bytes) have arrived, so the experiment now
  // waits for the reply to kRLInit, which this core never sends.
  pollfd waiting{.fd = listener, .events = POLLIN, .revents = 0};
  ASSERT_EQ(::poll(&waiting, 1, static_cast<int>(std::chrono::milliseconds(kWait).count())), 1) << "no connection";
  const int connection = ::accept(listener, nullptr, nullptr);
  ASSERT_GE(connection, 0);
  std::size_t received = 0;
  char bytes[64];
  while (received < 16) {
    pollfd readable{.fd = connection, .events = POLLIN, .revents = 0};
    ASSERT_EQ(::poll(&readable, 1, static_cast<int>(std::chrono::milliseconds(kWait).count())), 1) << "no kRLInit";
    const ssize_t got = ::read(connection, bytes, sizeof bytes);
    ASSERT_GT(got, 0) << "the experiment closed before sending kRLInit";
    received += static_cast<std::size_t>(got);
  }

  experiment.Signal(SIGTERM);
  const std::optional<int> status = experiment.WaitForExit(std::chrono::seconds(10));
  ::close(connection);
  ::close(listener);
  fs::remove_all(out);
  ASSERT_TRUE(status && WIFEXITED(*status)) << (status ? DescribeWaitStatus(*status) : "still running 10 s after SIGTERM");
  EXPECT_EQ(WEXITSTATUS(*status), 143);
}

}  // namespace rlbridge::testing
