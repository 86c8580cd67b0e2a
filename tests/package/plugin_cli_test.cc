// Plugins as a user meets them: the real rlbridge binary loads the example plugin (built in this
// tree from examples/) with --plugin or RLBRIDGE_PLUGIN_PATH, lists its components, runs them,
// and serves them over RL-Glue to `rlbridge core` beside built-in ones; a refused library stops the
// command with exit code 2 and says why.
#include <sys/wait.h>

#include <chrono>
#include <cstdlib>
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
#include "tests/ui/ui_client.h"

namespace rlbridge::testing {
namespace {

namespace fs = std::filesystem;
using ::testing::AllOf;
using ::testing::Contains;
using ::testing::HasSubstr;
constexpr std::chrono::seconds kWait{60};  // bounds a hung process only

struct Finished {
  int exit_code = -1;
  std::vector<std::string> lines;  // stdout and stderr, interleaved as printed
};

// Runs `rlbridge args...` to its end with stderr joined to stdout.
Finished RunRlbridge(const std::vector<std::string>& args) {
  std::vector<std::string> argv{"/bin/sh", "-c", "exec \"$@\" 2>&1", "sh", RlbridgeBinary()};
  argv.insert(argv.end(), args.begin(), args.end());
  ChildProcess child(argv);
  Finished finished;
  while (auto line = child.ReadLine(kWait)) finished.lines.push_back(*line);
  const std::optional<int> status = child.WaitForExit(kWait);
  if (status && WIFEXITED(*status)) finished.exit_code = WEXITSTATUS(*status);
  return finished;
}

std::vector<std::string> CsvRows(const fs::path& file) {
  std::ifstream in(file);
  std::vector<std::string> rows;
  for (std::string line; std::getline(in, line);) rows.push_back(line);
  return rows;
}

class PluginCliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = fs::path(::testing::TempDir()) /
              ("rlbridge-plugin-cli-" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(folder_);
    fs::create_directories(folder_);
  }
  void TearDown() override { fs::remove_all(folder_); }

  const std::string plugin_ = CORRIDOR_PLUGIN;
  fs::path folder_;
};

std::string CorridorListing() {
  return "    corridor: walk right to the end of a corridor (rlbridge example) [plugin " +
         fs::canonical(CORRIDOR_PLUGIN).string() + "]";
}

TEST_F(PluginCliTest, ListShowsThePluginsComponentsAndWhereTheyCameFrom) {
  const Finished list = RunRlbridge({"list", "--plugin", plugin_});
  EXPECT_EQ(list.exit_code, 0);
  EXPECT_THAT(list.lines, Contains(CorridorListing()));
  EXPECT_THAT(list.lines, Contains(HasSubstr("    right-walker: step right, or at random")));
  EXPECT_THAT(list.lines, Contains(HasSubstr("length  int, default 10, in [2, 1000000]")));
}

TEST_F(PluginCliTest, ThePluginPathLoadsEveryLibSoOfItsDirectories) {
  ::setenv("RLBRIDGE_PLUGIN_PATH", fs::path(CORRIDOR_PLUGIN).parent_path().c_str(), 1);
  const Finished list = RunRlbridge({"list"});
  ::unsetenv("RLBRIDGE_PLUGIN_PATH");
  EXPECT_EQ(list.exit_code, 0);
  EXPECT_THAT(list.lines, Contains(CorridorListing()));
}

TEST_F(PluginCliTest, RunPairsThePluginsAgentAndEnvironment) {
  const Finished run = RunRlbridge({"run", "--plugin", plugin_, "--agent", "right-walker", "--env", "corridor",
                                    "--episodes", "3", "--env.length", "5", "--out", folder_.string()});
  ASSERT_EQ(run.exit_code, 0) << ::testing::PrintToString(run.lines);
  EXPECT_EQ(CsvRows(folder_ / "episodes.csv"),
            (std::vector<std::string>{"episode,episode_length,episode_return", "1,4,-4", "2,4,-4", "3,4,-4"}));
}

// The RL-Glue session of `rlbridge core`, a served environment and agent, and `rlbridge experiment`.
std::vector<std::string> ServedEpisodes(const std::vector<std::string>& serve_env, const std::vector<std::string>& serve_agent,
                                        const fs::path& out) {
  CoreProcess core;
  const std::string port = std::to_string(core.port());
  auto with_port = [&](std::vector<std::string> argv) {
    argv.insert(argv.begin(), RlbridgeBinary());
    argv.insert(argv.end(), {"--port", port});
    return argv;
  };
  ChildProcess environment(with_port(serve_env));
  ChildProcess agent(with_port(serve_agent));
  environment.ForwardStdoutToStderr();
  agent.ForwardStdoutToStderr();
  ChildProcess experiment(with_port({"experiment", "--episodes", "3", "--max-steps", "200", "--out", out.string()}));
  experiment.ForwardStdoutToStderr();
  const std::optional<int> status = experiment.WaitForExit(kWait);
  EXPECT_TRUE(status && WIFEXITED(*status) && WEXITSTATUS(*status) == 0)
      << (status ? DescribeWaitStatus(*status) : "still running");
  for (ChildProcess* served : {&environment, &agent}) {
    const std::optional<int> served_status = served->WaitForExit(kWait);
    EXPECT_TRUE(served_status && WIFEXITED(*served_status) && WEXITSTATUS(*served_status) == 0)
        << "a served component: " << (served_status ? DescribeWaitStatus(*served_status) : "still running");
  }
  return CsvRows(out / "episodes.csv");
}

TEST_F(PluginCliTest, ThePluginsEnvironmentServedOverRLGluePlaysABuiltInAgent) {
  const auto rows = ServedEpisodes({"serve-env", "corridor", "--plugin", plugin_, "--length", "5"},
                                   {"serve-agent", "q-learning"}, folder_);
  ASSERT_EQ(rows.size(), 4u) << ::testing::PrintToString(rows);
  for (std::size_t episode = 1; episode < rows.size(); ++episode) {
    // Only the corridor pays exactly -1 per step and ends every episode at its far end.
    std::istringstream row(rows[episode]);
    std::string number, length, episode_return;
    std::getline(row, number, ',');
    std::getline(row, length, ',');
    std::getline(row, episode_return);
    EXPECT_EQ(number, std::to_string(episode));
    EXPECT_GE(std::stoi(length), 4) << rows[episode];
    EXPECT_LT(std::stoi(length), 200) << "the episode reached the corridor's end: " << rows[episode];
    EXPECT_EQ(std::stoi(episode_return), -std::stoi(length)) << rows[episode];
  }
}

TEST_F(PluginCliTest, ThePluginsAgentServedOverRLGlueWalksStraightThrough) {
  const auto rows = ServedEpisodes({"serve-env", "corridor", "--plugin", plugin_, "--length", "6"},
                                   {"serve-agent", "right-walker", "--plugin", plugin_}, folder_);
  EXPECT_EQ(rows, (std::vector<std::string>{"episode,episode_length,episode_return", "1,5,-5", "2,5,-5", "3,5,-5"}));
}

TEST_F(PluginCliTest, ARefusedLibraryStopsTheCommandWithExitCode2AndSaysWhy) {
  const Finished run = RunRlbridge({"run", "--plugin", OTHER_VERSION_PLUGIN, "--agent", "random", "--env", "grid",
                                    "--out", folder_.string()});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_THAT(run.lines, Contains(HasSubstr("rlbridge run: plugin '" + std::string(OTHER_VERSION_PLUGIN) +
                                            "': built against rlbridge 0.0.9")));
  const Finished serve = RunRlbridge({"serve-env", "corridor", "--plugin", "/nonexistent/libcorridor.so"});
  EXPECT_EQ(serve.exit_code, 2);
  EXPECT_THAT(serve.lines,
              Contains(HasSubstr("rlbridge serve-env: plugin '/nonexistent/libcorridor.so': no such file")));
}

TEST_F(PluginCliTest, UiOffersThePluginsComponentsAndRunsThem) {
  ChildProcess ui({RlbridgeBinary(), "ui", "--plugin", plugin_, "--port", "0", "--out", folder_.string()});
  const auto url = ui.WaitForLineStartingWith("rlbridge ui: listening on http://127.0.0.1:", kWait);
  ASSERT_TRUE(url);
  const auto port = static_cast<std::uint16_t>(std::stoi(url->substr(0, url->find('/'))));
  const nlohmann::json components = ui::testing::Get(port, "/api/components").Json();
  const auto named = [](const nlohmann::json& list, const std::string& name) {
    for (const auto& component : list)
      if (component.value("name", "") == name) return true;
    return false;
  };
  EXPECT_TRUE(named(components["environments"], "corridor")) << components.dump();
  EXPECT_TRUE(named(components["agents"], "right-walker")) << components.dump();
  const auto started = ui::testing::Post(
      port, "/api/experiments",
      R"({"agent":"right-walker","environment":"corridor","parameters":{"experiment.episodes":"3","env.length":"6"}})");
  EXPECT_EQ(started.status, 201u) << started.body;

  const Finished refused = RunRlbridge({"ui", "--plugin", "/nonexistent/libcorridor.so", "--port", "0"});
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_THAT(refused.lines, Contains(HasSubstr("rlbridge ui: plugin '/nonexistent/libcorridor.so': no such file")));
}

// The manifests of a sweep folder, one per complete run.
std::vector<fs::path> Manifests(const fs::path& sweep) {
  std::vector<fs::path> manifests;
  for (const auto& entry : fs::recursive_directory_iterator(sweep))
    if (entry.path().filename() == "manifest.json") manifests.push_back(entry.path());
  return manifests;
}

// 2 settings of the plugin's corridor length x 1 seed, with the plugin's agent.
std::vector<std::string> CorridorSweep(const fs::path& out, std::vector<std::string> more = {}) {
  std::vector<std::string> args{"sweep", "--agent", "right-walker", "--env", "corridor", "--episodes", "2",
                                "--sweep", "env.length=4,6", "--out", out.string()};
  args.insert(args.end(), more.begin(), more.end());
  return args;
}

TEST_F(PluginCliTest, SweepRunsThePluginsComponentsFromPluginOrThePluginPath) {
  const Finished without = RunRlbridge(CorridorSweep(folder_ / "none"));
  EXPECT_EQ(without.exit_code, 2) << "no plugin: no agent 'right-walker'";
  const Finished swept = RunRlbridge(CorridorSweep(folder_ / "flag", {"--plugin", plugin_}));
  ASSERT_EQ(swept.exit_code, 0) << ::testing::PrintToString(swept.lines);
  EXPECT_EQ(Manifests(folder_ / "flag").size(), 2u);
  ::setenv("RLBRIDGE_PLUGIN_PATH", fs::path(CORRIDOR_PLUGIN).parent_path().c_str(), 1);
  const Finished on_path = RunRlbridge(CorridorSweep(folder_ / "path"));
  ::unsetenv("RLBRIDGE_PLUGIN_PATH");
  ASSERT_EQ(on_path.exit_code, 0) << ::testing::PrintToString(on_path.lines);
  EXPECT_EQ(Manifests(folder_ / "path").size(), 2u);
  const Finished aggregate = RunRlbridge({"aggregate", (folder_ / "flag").string()});
  EXPECT_THAT(aggregate.lines, Contains(HasSubstr("corridor env.length=4  env.length=4  1/1 runs  -3")));
  EXPECT_THAT(aggregate.lines, Contains(HasSubstr("corridor env.length=6  env.length=6  1/1 runs  -5")));
}

// A Slurm array task loads what the submitting sweep loaded: its --plugin files by absolute path
// and the plugin path as it was.
TEST_F(PluginCliTest, SweepTaskRunsThePluginsComponentsAsTheArrayScriptSays) {
  const fs::path lab_plugins = folder_ / "lab-plugins";  // the plugin path must name directories that exist
  fs::create_directories(lab_plugins);
  ::setenv("RLBRIDGE_PLUGIN_PATH", lab_plugins.c_str(), 1);
  const Finished dry = RunRlbridge(CorridorSweep(folder_ / "s", {"--plugin", plugin_, "--launcher", "slurm", "--dry-run"}));
  ::unsetenv("RLBRIDGE_PLUGIN_PATH");
  ASSERT_EQ(dry.exit_code, 0) << ::testing::PrintToString(dry.lines);
  EXPECT_THAT(dry.lines, Contains(HasSubstr(" --plugin '" + fs::absolute(plugin_).string() + "'")));
  EXPECT_THAT(dry.lines, Contains("export RLBRIDGE_PLUGIN_PATH='" + lab_plugins.string() + "'"));
  const std::string dir = (folder_ / "s").string();
  EXPECT_EQ(RunRlbridge({"sweep-task", dir, "--task", "0"}).exit_code, 1) << "no plugin: the run fails";
  const Finished task = RunRlbridge({"sweep-task", dir, "--task", "1", "--plugin", plugin_});
  ASSERT_EQ(task.exit_code, 0) << ::testing::PrintToString(task.lines);
  const Finished retry = RunRlbridge({"sweep-task", dir, "--task", "0", "--plugin", plugin_});
  ASSERT_EQ(retry.exit_code, 0) << ::testing::PrintToString(retry.lines);
  EXPECT_EQ(Manifests(folder_ / "s").size(), 2u);
  const Finished aggregate = RunRlbridge({"aggregate", dir});
  EXPECT_EQ(aggregate.exit_code, 0) << ::testing::PrintToString(aggregate.lines);
}

TEST_F(PluginCliTest, PresentDrawsThePluginsAgentOnABuiltInEnvironment) {
  const std::vector<std::string> present{"present", "--agent", "right-walker", "--env", "grid", "--max-steps", "5",
                                         "--out", (folder_ / "frames").string()};
  EXPECT_EQ(RunRlbridge(present).exit_code, 2) << "no plugin: no agent 'right-walker'";
  std::vector<std::string> with_plugin = present;
  with_plugin.insert(with_plugin.end(), {"--plugin", plugin_});
  const Finished drawn = RunRlbridge(with_plugin);
  ASSERT_EQ(drawn.exit_code, 0) << ::testing::PrintToString(drawn.lines);
  EXPECT_TRUE(fs::exists(folder_ / "frames" / "summary.png"));
  ::setenv("RLBRIDGE_PLUGIN_PATH", fs::path(CORRIDOR_PLUGIN).parent_path().c_str(), 1);
  std::vector<std::string> on_path = present;
  on_path.back() = (folder_ / "frames-path").string();
  const Finished drawn_on_path = RunRlbridge(on_path);
  ::unsetenv("RLBRIDGE_PLUGIN_PATH");
  ASSERT_EQ(drawn_on_path.exit_code, 0) << ::testing::PrintToString(drawn_on_path.lines);
  EXPECT_TRUE(fs::exists(folder_ / "frames-path" / "summary.png"));
}

std::string ReadText(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// Each run is a process of its own: a run that throws, segfaults or aborts ends as "failed" with
// its log saying how, and the sweep's other runs complete.
TEST_F(PluginCliTest, ASweepRunThatThrowsOrDiesOfASignalFailsAloneWithItsLog) {
  for (const std::string command : {"sweep", "sweep-task"}) {
    const fs::path dir = folder_ / command;
    std::vector<std::string> sweep{"sweep", "--plugin", FAULTY_PLUGIN, "--agent", "random", "--env", "faulty",
                                   "--episodes", "2", "--sweep", "env.fault=0,1,2,3", "--out", dir.string()};
    if (command == "sweep-task") sweep.insert(sweep.end(), {"--launcher", "slurm", "--dry-run", "--chunk", "4"});
    const Finished swept = RunRlbridge(sweep);
    if (command == "sweep-task") {
      ASSERT_EQ(swept.exit_code, 0) << ::testing::PrintToString(swept.lines);
      const Finished task = RunRlbridge({"sweep-task", dir.string(), "--task", "0", "--chunk", "4", "--jobs", "2",
                                         "--plugin", FAULTY_PLUGIN});
      EXPECT_EQ(task.exit_code, 1) << ::testing::PrintToString(task.lines);
    } else {
      EXPECT_EQ(swept.exit_code, 1) << ::testing::PrintToString(swept.lines);
    }
    const auto run_of = [&](const std::string& fault) {
      // The setting's folder also holds its aggregate tables; the run is the seed-* folder.
      for (const auto& entry : fs::directory_iterator(dir / ("env.fault=" + fault)))
        if (entry.is_directory() && entry.path().filename().string().starts_with("seed-")) return entry.path();
      return fs::path();
    };
    EXPECT_THAT(ReadText(run_of("0") / "manifest.json"), HasSubstr("\"status\": \"complete\"")) << command;
    const std::vector<std::pair<std::string, std::string>> failures{
        {"1", "faulty: thrown as asked (fault=1)"},
        {"2", "the run's process was killed by signal 11 (SIGSEGV"},
        {"3", "the run's process was killed by signal 6 (SIGABRT"}};
    for (const auto& [fault, why] : failures) {
      const std::string manifest = ReadText(run_of(fault) / "manifest.json");
      EXPECT_THAT(manifest, HasSubstr("\"status\": \"failed\"")) << command << " fault=" << fault;
      EXPECT_THAT(manifest, HasSubstr(why)) << command << " fault=" << fault;
      EXPECT_THAT(ReadText(run_of(fault) / "run.log"), AllOf(HasSubstr(": failed: "), HasSubstr(why.substr(0, 20))))
          << command << " fault=" << fault;
    }
    const Finished aggregate = RunRlbridge({"aggregate", dir.string()});
    EXPECT_EQ(aggregate.exit_code, 1);
    EXPECT_THAT(aggregate.lines, Contains(HasSubstr("env.fault=0  1/1 runs")));
    EXPECT_THAT(aggregate.lines, Contains(HasSubstr("killed by signal 11")));
  }
}

}  // namespace
}  // namespace rlbridge::testing
