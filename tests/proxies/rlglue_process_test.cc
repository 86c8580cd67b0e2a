// The rlglue proxies in the real `rlbridge run`, each facing a separate process: the independent
// Python RL-Glue peer (tests/python/rlglue_peer.py) — a native agent learning a remote chain, a
// remote agent learning the native grid — and our own served continuous components, whose runs
// through a proxy must equal the native runs to the last bit ((double, int) and (double, double)). Readiness is the proxy's printed port line, never a sleep.
#include <sys/wait.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/net/support/child_process.h"
#include "tests/net/support/core_process.h"

namespace rlbridge::proxies {
namespace {

using rlbridge::testing::ChildProcess;
using rlbridge::testing::DescribeWaitStatus;
using rlbridge::testing::RlbridgeBinary;

// Bounds on a hung process only; a passing run takes well under a second of them.
constexpr std::chrono::seconds kStartWait{60};
constexpr std::chrono::seconds kRunWait{180};

// `rlbridge <arguments>` with its stderr (where the proxy prints its port) on the pipe we read.
ChildProcess StartRlbridge(const std::vector<std::string>& arguments) {
  std::vector<std::string> argv{"/bin/sh", "-c", "exec \"$0\" \"$@\" 2>&1", RlbridgeBinary()};
  argv.insert(argv.end(), arguments.begin(), arguments.end());
  return ChildProcess(argv);
}

// Reads the proxy's "rlglue proxy listening on 127.0.0.1:<port> for an <role>" line.
std::string WaitForProxyPort(ChildProcess& run, const std::string& role) {
  const std::optional<std::string> rest = run.WaitForLineStartingWith("rlglue proxy listening on 127.0.0.1:", kStartWait);
  if (!rest) return "";
  const std::string port = rest->substr(0, rest->find(' '));
  EXPECT_EQ(*rest, port + " for an " + role);
  return port;
}

bool ExitedWithZero(const std::optional<int>& status) {
  return status && WIFEXITED(*status) && WEXITSTATUS(*status) == 0;
}

std::string Describe(const std::optional<int>& status) {
  return status ? DescribeWaitStatus(*status) : "still running at the deadline";
}

// The episode_return column (the second) of a report written with columns=episode;episode_return.
std::vector<double> EpisodeReturns(const std::filesystem::path& csv) {
  std::ifstream file(csv);
  std::string line;
  std::getline(file, line);
  EXPECT_EQ(line, "episode,episode_return");
  std::vector<double> returns;
  while (std::getline(file, line)) returns.push_back(std::stod(line.substr(line.find(',') + 1)));
  return returns;
}

std::filesystem::path TempCsv(const std::string& name) {
  const std::filesystem::path path = std::filesystem::path(::testing::TempDir()) / name;
  std::filesystem::remove(path);
  return path;
}

constexpr const char* kLengthsAndReturns = "file=r.csv,every=episode,columns=episode;episode_length;episode_return";

std::string ReadWhole(const std::filesystem::path& path) {
  std::ifstream file(path);
  return {std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>()};
}

TEST(RLGlueProcessTest, NativeQLearningLearnsTheRemotePythonChain) {
  const std::filesystem::path csv = TempCsv("rlglue_process_chain.csv");
  // Greedy (epsilon 0): the zero-initialised table is optimistic for -1 rewards, so the agent
  // explores by itself, and the last episodes show the learned policy without random steps.
  ChildProcess run = StartRlbridge({"run", "--env", "rlglue", "--env.port", "0", "--agent", "q-learning",
                                    "--agent.epsilon", "0", "--agent.beta", "0.5", "--episodes", "30", "--seed", "1",
                                    "--report", "file=" + csv.string() + ",every=episode,columns=episode;episode_return"});
  const std::string port = WaitForProxyPort(run, "environment");
  ASSERT_NE(port, "") << "rlbridge run printed no proxy port";
  run.ForwardStdoutToStderr();
  ChildProcess chain({RLBRIDGE_PYTHON, RLBRIDGE_PYTHON_PEER, "environment", "--port", port, "--length", "8"});

  const std::optional<int> run_status = run.WaitForExit(kRunWait);
  const std::optional<int> chain_status = chain.WaitForExit(kRunWait);

  ASSERT_TRUE(ExitedWithZero(run_status)) << "rlbridge run " << Describe(run_status);
  EXPECT_TRUE(ExitedWithZero(chain_status)) << "the Python chain " << Describe(chain_status);
  const std::vector<double> returns = EpisodeReturns(csv);
  ASSERT_EQ(returns.size(), 30u);
  // 8 cells: 7 moves right, -1 each but 0 for the one that reaches the end (rlglue_peer.py's chain).
  EXPECT_LT(returns.front(), -6);
  EXPECT_THAT(std::vector<double>(returns.end() - 5, returns.end()), ::testing::Each(-6.0));
}

TEST(RLGlueProcessTest, RemotePythonTabularQAgentRunsTheNativeGrid) {
  const std::filesystem::path csv = TempCsv("rlglue_process_grid.csv");
  ChildProcess run = StartRlbridge({"run", "--env", "grid", "--env.grid_type", "cichosz-phd", "--agent", "rlglue",
                                    "--agent.port", "0", "--episodes", "20", "--max-steps", "300", "--seed", "1",
                                    "--report", "file=" + csv.string() + ",every=episode,columns=episode;episode_return"});
  const std::string port = WaitForProxyPort(run, "agent");
  ASSERT_NE(port, "") << "rlbridge run printed no proxy port";
  run.ForwardStdoutToStderr();
  ChildProcess agent({RLBRIDGE_PYTHON, RLBRIDGE_PYTHON_PEER, "agent", "--port", port, "--kind", "tabular-q",
                      "--seed", "1"});

  const std::optional<int> run_status = run.WaitForExit(kRunWait);
  const std::optional<int> agent_status = agent.WaitForExit(kRunWait);

  ASSERT_TRUE(ExitedWithZero(run_status)) << "rlbridge run " << Describe(run_status);
  EXPECT_TRUE(ExitedWithZero(agent_status)) << "the Python agent " << Describe(agent_status);
  const std::vector<double> returns = EpisodeReturns(csv);
  ASSERT_EQ(returns.size(), 20u);
  // No episode beats the map's shortest path (20 moves, return -19, COMPONENTS.md §4.7), and none
  // can be worse than -1 for each of the 300 steps allowed.
  EXPECT_THAT(returns, ::testing::Each(::testing::AllOf(::testing::Le(-19.0), ::testing::Ge(-300.0))));
  // The goal was reached at least once (a -300 episode was cut off at the step limit).
  EXPECT_THAT(returns, ::testing::Contains(::testing::Gt(-300.0)));
}

// The episode lengths and returns of `rlbridge run ... --seed 3 --episodes 3 --max-steps 50` into a
// fresh folder, the native experiment without proxies.
std::string NativeReturns(const std::string& environment, const std::string& agent, const std::string& folder) {
  const std::filesystem::path out = std::filesystem::path(::testing::TempDir()) / folder;
  std::filesystem::remove_all(out);
  ChildProcess run = StartRlbridge({"run", "--env", environment, "--agent", agent, "--seed", "3", "--episodes", "3",
                                    "--max-steps", "50", "--out", out.string(), "--report", kLengthsAndReturns});
  run.ForwardStdoutToStderr();
  const std::optional<int> status = run.WaitForExit(kRunWait);
  EXPECT_TRUE(ExitedWithZero(status)) << "native rlbridge run " << Describe(status);
  return ReadWhole(out / "r.csv");
}

// The same experiment with one side behind an rlglue proxy and served by `rlbridge serve-*` with the
// same seed, so both runs draw the same numbers: any double lost or rounded on the wire shows as a
// different return.
std::string ProxiedReturns(const std::vector<std::string>& proxied_run, const std::string& proxy_role,
                           const std::vector<std::string>& serve, const std::string& folder) {
  const std::filesystem::path out = std::filesystem::path(::testing::TempDir()) / folder;
  std::filesystem::remove_all(out);
  std::vector<std::string> arguments = proxied_run;
  arguments.insert(arguments.end(), {"--seed", "3", "--episodes", "3", "--max-steps", "50", "--out", out.string(),
                                     "--report", kLengthsAndReturns});
  ChildProcess run = StartRlbridge(arguments);
  const std::string port = WaitForProxyPort(run, proxy_role);
  EXPECT_NE(port, "") << "rlbridge run printed no proxy port";
  if (port.empty()) return "";
  run.ForwardStdoutToStderr();
  std::vector<std::string> served{RlbridgeBinary()};
  served.insert(served.end(), serve.begin(), serve.end());
  served.insert(served.end(), {"--port", port, "--seed", "3"});
  ChildProcess remote(served);
  const std::optional<int> run_status = run.WaitForExit(kRunWait);
  const std::optional<int> remote_status = remote.WaitForExit(kRunWait);
  EXPECT_TRUE(ExitedWithZero(run_status)) << "proxied rlbridge run " << Describe(run_status);
  EXPECT_TRUE(ExitedWithZero(remote_status)) << "rlbridge " << serve.front() << " " << Describe(remote_status);
  return ReadWhole(out / "r.csv");
}

TEST(RLGlueProcessTest, NeuralActorCriticOnAServedCartPoleThroughTheEnvironmentProxyEqualsTheNativeRun) {
  const std::string native = NativeReturns("cart-pole-swing-up", "actor-critic", "native_cart_pole");
  const std::string proxied = ProxiedReturns({"run", "--env", "rlglue", "--env.port", "0", "--agent", "actor-critic",
                                              "--problem-type", "double-int"},
                                             "environment", {"serve-env", "cart-pole-swing-up"}, "proxied_cart_pole");
  ASSERT_THAT(native, ::testing::StartsWith("episode,episode_length,episode_return\n1,"));
  EXPECT_EQ(proxied, native);
}

TEST(RLGlueProcessTest, ServedGaussianActorCriticThroughTheAgentProxyLiftsTheNativeWeightAsTheNativeRunDoes) {
  const std::string native = NativeReturns("robot-weightlifting", "actor-critic", "native_weightlifting");
  const std::string proxied = ProxiedReturns({"run", "--env", "robot-weightlifting", "--agent", "rlglue", "--agent.port",
                                              "0", "--problem-type", "double-double"},
                                             "agent", {"serve-agent", "actor-critic"}, "proxied_weightlifting");
  ASSERT_THAT(native, ::testing::StartsWith("episode,episode_length,episode_return\n1,"));
  EXPECT_EQ(proxied, native);
}

}  // namespace
}  // namespace rlbridge::proxies
