// Whole processes over loopback: `rlbridge core --port 0` (ready once it printed its port), a served
// environment, a served agent or the independent Python agent, and `rlbridge experiment`.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <sstream>
#include <string>
#include <vector>

#include "tests/net/support/child_process.h"
#include "tests/net/support/core_process.h"

namespace rlbridge::testing {
namespace {

// Bounds on waiting for a process that is stuck, so a failure shows instead of a hang; no test
// outcome depends on how long anything takes.
constexpr auto kSessionDeadline = std::chrono::minutes(3);

struct Episode {
  double episode_return = 0;
  long steps = 0;
};

// Reads `rlbridge experiment`'s "episode k: return R, steps S" lines until its stdout closes.
std::vector<Episode> ReadEpisodes(ChildProcess& experiment) {
  std::vector<Episode> episodes;
  while (auto line = experiment.ReadLine(kSessionDeadline)) {
    const std::string prefix = "episode " + std::to_string(episodes.size() + 1) + ": return ";
    if (!line->starts_with(prefix)) continue;  // log lines
    const std::string rest = line->substr(prefix.size());
    const std::size_t comma = rest.find(", steps ");
    episodes.push_back({std::stod(rest.substr(0, comma)), std::stol(rest.substr(comma + 8))});
  }
  return episodes;
}

void ExpectCleanExit(ChildProcess& process, const char* who) {
  const auto status = process.WaitForExit(kSessionDeadline);
  ASSERT_TRUE(status.has_value()) << who << " still running";
  EXPECT_TRUE(WIFEXITED(*status) && WEXITSTATUS(*status) == 0) << who << " " << DescribeWaitStatus(*status);
}

std::vector<std::string> ServeGrid(std::uint16_t port) {
  return {RlbridgeBinary(), "serve-env", "grid", "--port", std::to_string(port), "--grid_type", "cichosz-phd"};
}

std::string ReadFile(const std::filesystem::path& path) {
  std::ifstream file(path);
  return {std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>()};
}

double MeanReturn(const std::vector<Episode>& episodes, std::size_t from, std::size_t to) {
  double sum = 0;
  for (std::size_t i = from; i < to; ++i) sum += episodes[i].episode_return;
  return sum / static_cast<double>(to - from);
}

// A report path in the test folder with no file there: reports never replace an earlier run's file.
std::filesystem::path FreshTempFile(const std::string& name) {
  const std::filesystem::path path = std::filesystem::path(::testing::TempDir()) / name;
  std::filesystem::remove(path);
  return path;
}

TEST(ServeProcesses, ServedQLearningLearnsTheServedGridsShortestPathThroughTheCore) {
  CoreProcess core;
  const std::string port = std::to_string(core.port());
  const std::filesystem::path report = FreshTempFile("serve_grid_returns.csv");
  ChildProcess environment(ServeGrid(core.port()));
  // Greedy with Q starting at 0 (above every true value, rewards are -1) explores systematically;
  // beta = 1 is exact in this deterministic map, so the greedy path becomes the shortest one (by
  // episode 85 with these settings: 100 episodes leave a margin of whole episodes, not of time).
  ChildProcess agent({RlbridgeBinary(), "serve-agent", "q-learning", "--port", port, "--seed", "3", "--epsilon", "0",
                      "--agent.beta", "1"});
  ChildProcess experiment({RlbridgeBinary(), "experiment", "--port", port, "--episodes", "100", "--report",
                           "file=" + report.string() + ",every=episode,columns=episode;episode_length;episode_return"});

  const std::vector<Episode> episodes = ReadEpisodes(experiment);
  ExpectCleanExit(experiment, "experiment");
  ExpectCleanExit(agent, "serve-agent");
  ExpectCleanExit(environment, "serve-env");

  ASSERT_EQ(episodes.size(), 100u);
  // CichoszPhd: 20 steps from the start to the goal, -1 each but 0 for entering it (COMPONENTS.md §4.7).
  for (std::size_t i = 90; i < 100; ++i) {
    EXPECT_EQ(episodes[i].episode_return, -19) << "episode " << i + 1;
    EXPECT_EQ(episodes[i].steps, 20) << "episode " << i + 1;
  }
  EXPECT_LT(episodes.front().episode_return, -19);

  // Serving changes nothing: the same agent, environment and seed run natively write the same report.
  const std::filesystem::path native = FreshTempFile("native_grid_returns.csv");
  ChildProcess run({RlbridgeBinary(), "run", "--agent", "q-learning", "--env", "grid", "--env.grid_type", "cichosz-phd",
                    "--agent.epsilon", "0", "--agent.beta", "1", "--seed", "3", "--episodes", "100", "--report",
                    "file=" + native.string() + ",every=episode,columns=episode;episode_length;episode_return"});
  run.ForwardStdoutToStderr();
  ExpectCleanExit(run, "rlbridge run");
  const std::string served_csv = ReadFile(report);
  EXPECT_TRUE(served_csv.starts_with("episode,episode_length,episode_return\n1,")) << served_csv.substr(0, 200);
  EXPECT_EQ(served_csv, ReadFile(native));
}

TEST(ServeProcesses, StepByStepReportsSeeEveryStepOfTheSameEpisodes) {
  CoreProcess core;
  const std::string port = std::to_string(core.port());
  const std::filesystem::path report = FreshTempFile("serve_grid_steps.csv");
  ChildProcess environment(ServeGrid(core.port()));
  ChildProcess agent({RlbridgeBinary(), "serve-agent", "q-learning", "--port", port, "--epsilon", "0", "--beta", "1"});
  // A per-step column forces RL_start/RL_step instead of RL_episode.
  ChildProcess experiment({RlbridgeBinary(), "experiment", "--port", port, "--episodes", "3", "--report",
                           "file=" + report.string() + ",every=episode,columns=episode;reward:sum;reward:count"});
  const std::vector<Episode> episodes = ReadEpisodes(experiment);
  ExpectCleanExit(experiment, "experiment");
  ExpectCleanExit(agent, "serve-agent");
  ExpectCleanExit(environment, "serve-env");
  ASSERT_EQ(episodes.size(), 3u);

  std::istringstream rows(ReadFile(report));
  std::string line;
  std::getline(rows, line);
  EXPECT_EQ(line, "episode,reward:sum,reward:count");
  for (const Episode& episode : episodes) {
    ASSERT_TRUE(std::getline(rows, line));
    const std::size_t first = line.find(','), second = line.find(',', first + 1);
    EXPECT_EQ(std::stod(line.substr(first + 1, second - first - 1)), episode.episode_return) << line;
    EXPECT_EQ(std::stol(line.substr(second + 1)), episode.steps) << line;
  }
}

TEST(ServeProcesses, PythonTabularQAgentImprovesOnTheServedGrid) {
  CoreProcess core;
  const std::string port = std::to_string(core.port());
  ChildProcess environment(ServeGrid(core.port()));
  ChildProcess agent({RLBRIDGE_PYTHON, RLBRIDGE_PYTHON_PEER, "agent", "--kind", "tabular-q", "--port", port, "--seed", "5",
                      "--alpha", "0.5", "--epsilon", "0.05"});
  const std::filesystem::path report = FreshTempFile("serve_python_returns.csv");
  ChildProcess experiment({RlbridgeBinary(), "experiment", "--port", port, "--episodes", "60", "--report",
                           "file=" + report.string()});
  const std::vector<Episode> episodes = ReadEpisodes(experiment);
  ExpectCleanExit(experiment, "experiment");
  ExpectCleanExit(agent, "python agent");
  ExpectCleanExit(environment, "serve-env");

  ASSERT_EQ(episodes.size(), 60u);
  EXPECT_GT(MeanReturn(episodes, 50, 60), MeanReturn(episodes, 0, 10));
  for (const Episode& episode : episodes) EXPECT_LE(episode.episode_return, -19);  // no path beats the shortest
}

// (double state, double action) over the wire: the Python peer's random agent draws its torques
// from the task spec's ACTIONS DOUBLES bounds of the served weightlifting arm.
TEST(ServeProcesses, PythonRandomAgentLiftsTheServedContinuousWeightlifting) {
  CoreProcess core;
  const std::string port = std::to_string(core.port());
  ChildProcess environment({RlbridgeBinary(), "serve-env", "robot-weightlifting", "--port", port});
  ChildProcess agent({RLBRIDGE_PYTHON, RLBRIDGE_PYTHON_PEER, "agent", "--kind", "random", "--port", port, "--seed", "2"});
  const std::filesystem::path report = FreshTempFile("serve_python_weightlifting.csv");
  ChildProcess experiment({RlbridgeBinary(), "experiment", "--port", port, "--episodes", "5", "--max-steps", "100",
                           "--report", "file=" + report.string()});
  const std::vector<Episode> episodes = ReadEpisodes(experiment);
  ExpectCleanExit(experiment, "experiment");
  ExpectCleanExit(agent, "python agent");
  ExpectCleanExit(environment, "serve-env");

  ASSERT_EQ(episodes.size(), 5u);
  for (const Episode& episode : episodes) {
    EXPECT_GE(episode.steps, 1);
    EXPECT_LE(episode.steps, 100);
    // Each reward lies in the described range (-100, 10) (environments/robot_weightlifting.h).
    EXPECT_GT(episode.episode_return, -100.0 * static_cast<double>(episode.steps));
    EXPECT_LT(episode.episode_return, 10.0 * static_cast<double>(episode.steps));
  }
}

TEST(ServeProcesses, ExperimentWithoutACoreExitsNonZeroSayingSo) {
  // A port nobody listens on: bind one, then close it.
  std::uint16_t unused_port = 0;
  {
    CoreProcess probe;  // the simplest way to get a free port from the system is to let a core pick one
    unused_port = probe.port();
  }
  ChildProcess experiment({RlbridgeBinary(), "experiment", "--port", std::to_string(unused_port), "--connect-timeout",
                           "0.2", "--report", "file=" + FreshTempFile("none.csv").string()});
  const auto status = experiment.WaitForExit(kSessionDeadline);
  ASSERT_TRUE(status.has_value());
  EXPECT_TRUE(WIFEXITED(*status) && WEXITSTATUS(*status) == 1) << DescribeWaitStatus(*status);
}

}  // namespace
}  // namespace rlbridge::testing
