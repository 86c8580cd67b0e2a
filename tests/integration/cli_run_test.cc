// `rlbridge run` and `rlbridge list` as a user meets them: the built binary, run in a temporary
// folder, judged by its exit code, its stderr and the report files it leaves.
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/support/spawned_program.h"

#include <chrono>
#include <csignal>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace {

using rlbridge::testing::Finished;
using rlbridge::testing::ReadAll;
using rlbridge::testing::Spawn;
using rlbridge::testing::WaitFor;
using ::testing::HasSubstr;
using ::testing::StartsWith;


std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream stream(text);
  for (std::string line; std::getline(stream, line);) lines.push_back(line);
  return lines;
}


class CliRunTest : public ::testing::Test {
 protected:
  void SetUp() override {
    directory_ = std::filesystem::temp_directory_path() /
                 ("rlbridge-cli-" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    std::filesystem::remove_all(directory_);
    std::filesystem::create_directories(directory_);
  }
  void TearDown() override { std::filesystem::remove_all(directory_); }

  // Starts `rlbridge args...` in `folder` (inside the test's directory), stdout and stderr to files.
  pid_t Start(const std::vector<std::string>& args, const std::string& folder = ".") {
    return Spawn(RLBRIDGE_BINARY, args, directory_ / folder, directory_);
  }

  Finished Wait(pid_t pid) { return WaitFor(pid, directory_); }

  Finished Run(const std::vector<std::string>& args, const std::string& folder = ".") {
    return Wait(Start(args, folder));
  }

  std::string File(const std::string& path) { return ReadAll(directory_ / path); }

  // Starts an unlimited run, waits until its report has a row, sends `signal_number`.
  Finished InterruptOnceARowIsWritten(int signal_number) {
    const pid_t pid = Start({"run", "--env", "grid", "--agent", "q-learning", "--episodes", "0", "--out", ".", "--report",
                             "file=long.csv,every=episode,columns=episode;episode_length;episode_return;agent.td:mean"});
    // Readiness, not a delay: poll until the header and one row are on disk (the run never ends
    // by itself), failing if the process exits first.
    for (;;) {
      if (Lines(File("long.csv")).size() >= 2) break;
      int status = 0;
      if (waitpid(pid, &status, WNOHANG) == pid) {
        ADD_FAILURE() << "rlbridge exited before writing a row: " << File("stderr.txt");
        return {};
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    kill(pid, signal_number);
    return Wait(pid);
  }

  void ExpectEveryLineComplete(const std::string& text, std::size_t columns) {
    ASSERT_FALSE(text.empty());
    EXPECT_EQ(text.back(), '\n') << "the last row is cut";
    for (const std::string& line : Lines(text)) {
      EXPECT_EQ(static_cast<std::size_t>(std::count(line.begin(), line.end(), ',')), columns - 1) << line;
    }
  }

  std::filesystem::path directory_;
};

// `--out .`: the reports land in the folder the test names (the default is a fresh runs/ folder).
const std::vector<std::string> kGridQLearning{"run",      "--env",  "grid", "--agent", "q-learning", "--episodes",
                                              "20",       "--seed", "3",    "--out",   "."};

std::vector<std::string> With(std::vector<std::string> args, const std::vector<std::string>& more) {
  args.insert(args.end(), more.begin(), more.end());
  return args;
}

TEST_F(CliRunTest, WithoutReportsWritesOneRowPerEpisodeWithNumberLengthAndReturn) {
  const Finished finished = Run(kGridQLearning);
  ASSERT_EQ(finished.exit_code, 0) << finished.stderr_text;
  const auto lines = Lines(File("episodes.csv"));
  ASSERT_EQ(lines.size(), 21u);
  EXPECT_EQ(lines[0], "episode,episode_length,episode_return");
  EXPECT_THAT(lines[1], StartsWith("1,"));
  EXPECT_THAT(lines[20], StartsWith("20,"));
  EXPECT_THAT(finished.stderr_text, HasSubstr("wrote episodes.csv"));
}

TEST_F(CliRunTest, AgentEpsilonFlagChangesTheRunInEachSpelling) {
  ASSERT_EQ(Run(kGridQLearning, "default").exit_code, 0);
  ASSERT_EQ(Run(With(kGridQLearning, {"--agent.epsilon", "0.2"}), "spaced").exit_code, 0);
  ASSERT_EQ(Run(With(kGridQLearning, {"--agent.epsilon=0.2"}), "equals").exit_code, 0);
  ASSERT_EQ(Run(With(kGridQLearning, {"--param", "agent.epsilon=0.2"}), "param").exit_code, 0);
  const std::string changed = File("spaced/episodes.csv");
  EXPECT_NE(changed, File("default/episodes.csv")) << "epsilon 0.2 explores differently from the default 0.1";
  EXPECT_EQ(changed, File("equals/episodes.csv"));
  EXPECT_EQ(changed, File("param/episodes.csv"));
}

TEST_F(CliRunTest, TheSameSeedGivesIdenticalReportsAndAnotherSeedDoesNot) {
  ASSERT_EQ(Run(kGridQLearning, "a").exit_code, 0);
  ASSERT_EQ(Run(kGridQLearning, "b").exit_code, 0);
  ASSERT_EQ(Run(With(kGridQLearning, {"--seed", "4"}), "c").exit_code, 0);
  EXPECT_EQ(File("a/episodes.csv"), File("b/episodes.csv"));
  EXPECT_NE(File("a/episodes.csv"), File("c/episodes.csv"));
}

TEST_F(CliRunTest, SeveralRunsWritePerRunFilesWithSeedsMasterPlusKMinusOneAndTheAggregates) {
  const Finished finished = Run(With(kGridQLearning, {"--runs", "3", "--report", "file=r.csv"}), "series");
  ASSERT_EQ(finished.exit_code, 0) << finished.stderr_text;
  ASSERT_EQ(Run(With(kGridQLearning, {"--seed", "5", "--report", "file=r.csv"}), "single").exit_code, 0);
  EXPECT_EQ(File("series/r-3.csv"), File("single/r.csv")) << "run 3 of seed 3 is the run of seed 5";
  EXPECT_NE(File("series/r-1.csv"), File("series/r-2.csv"));
  const auto aggregate = Lines(File("series/r-aggregate.csv"));
  ASSERT_EQ(aggregate.size(), 21u);
  EXPECT_THAT(aggregate[0], StartsWith("n,mean(episode),std(episode),ci95(episode),mean(episode_length)"));
  EXPECT_THAT(aggregate[1], StartsWith("3,1,0,0,"));
  EXPECT_THAT(File("series/r-aggregate.tex"), HasSubstr("episode & episode\\_length & episode\\_return \\\\"));
  for (const char* name : {"r-1.csv", "r-2.csv", "r-3.csv", "r-aggregate.csv", "r-aggregate.tex"})
    EXPECT_THAT(finished.stderr_text, HasSubstr(name));
}

TEST_F(CliRunTest, ConfigFileIsReadAndFlagsOverrideIt) {
  std::ofstream(directory_ / "setting.json") << R"({
    "env": "grid", "agent": {"name": "q-learning", "epsilon": 0.2},
    "experiment": {"episodes": 7, "seed": 3}, "reports": ["file=from-config.csv"]})";
  const std::string config = (directory_ / "setting.json").string();
  ASSERT_EQ(Run({"run", "--config", config, "--out", "."}, "file").exit_code, 0);
  EXPECT_EQ(Lines(File("file/from-config.csv")).size(), 8u);

  ASSERT_EQ(Run({"run", "--config", config, "--episodes", "4", "--agent.epsilon", "0.3", "--out", "."}, "overridden")
                .exit_code,
            0);
  ASSERT_EQ(Run({"run", "--env", "grid", "--agent", "q-learning", "--episodes", "4", "--seed", "3", "--out", ".",
                 "--agent.epsilon", "0.3", "--report", "file=from-config.csv"},
                "flags")
                .exit_code,
            0);
  EXPECT_EQ(File("overridden/from-config.csv"), File("flags/from-config.csv"))
      << "the file's seed and report with the flags' episodes and epsilon";
}

TEST_F(CliRunTest, AReportSpecChoosesTriggerColumnsAndAccumulators) {
  ASSERT_EQ(Run(With(kGridQLearning, {"--report", "file=td.csv,every=5-episodes,columns=episode;episode_return:mean;"
                                                  "agent.td:min;agent.td:count"}))
                .exit_code,
            0);
  const auto lines = Lines(File("td.csv"));
  ASSERT_EQ(lines.size(), 5u);
  EXPECT_EQ(lines[0], "episode,episode_return:mean,agent.td:min,agent.td:count");
  EXPECT_THAT(lines[1], StartsWith("5,"));
  EXPECT_THAT(lines[4], StartsWith("20,"));
}

TEST_F(CliRunTest, UnknownComponentSuggestsTheClosestName) {
  const Finished finished = Run({"run", "--env", "grid", "--agent", "q-learnin"});
  EXPECT_EQ(finished.exit_code, 2);
  EXPECT_THAT(finished.stderr_text, StartsWith("rlbridge run: no agent 'q-learnin'; did you mean 'q-learning'? ("));
  EXPECT_EQ(std::count(finished.stderr_text.begin(), finished.stderr_text.end(), '\n'), 1) << "one line";
}

TEST_F(CliRunTest, OutOfBoundsParameterSaysTheBoundsAndFails) {
  const Finished finished = Run(With(kGridQLearning, {"--agent.epsilon", "0.9"}));
  EXPECT_EQ(finished.exit_code, 2);
  EXPECT_THAT(finished.stderr_text, StartsWith("rlbridge run: agent.epsilon: 0.9 is outside [0, 0.5]"));
  EXPECT_EQ(std::count(finished.stderr_text.begin(), finished.stderr_text.end(), '\n'), 1) << "one line";
  EXPECT_FALSE(std::filesystem::exists(directory_ / "episodes.csv")) << "nothing ran";
}

TEST_F(CliRunTest, UnknownParameterSuggestsTheClosestName) {
  const Finished finished = Run(With(kGridQLearning, {"--agent.epsilom", "0.1"}));
  EXPECT_EQ(finished.exit_code, 2);
  EXPECT_THAT(finished.stderr_text, HasSubstr("no parameter 'epsilom' on q-learning; did you mean 'epsilon'?"));
}

TEST_F(CliRunTest, BadReportSpecListsWhatIsValid) {
  const Finished finished = Run(With(kGridQLearning, {"--report", "file=a.csv,columns=agent.td:average"}));
  EXPECT_EQ(finished.exit_code, 2);
  EXPECT_THAT(finished.stderr_text, HasSubstr("no accumulator 'average'; valid: current, mean, sum, min, max, count"));
}

TEST_F(CliRunTest, MisspeltOptionSuggestsTheOption) {
  const Finished finished = Run({"run", "--env", "grid", "--agent", "random", "--episdoes", "3"});
  EXPECT_EQ(finished.exit_code, 2);
  EXPECT_THAT(finished.stderr_text, HasSubstr("unexpected argument '--episdoes'; did you mean '--episodes'?"));
}

TEST_F(CliRunTest, CtrlCStopsBetweenStepsKeepsWholeRowsAndExits130) {
  const Finished finished = InterruptOnceARowIsWritten(SIGINT);
  EXPECT_EQ(finished.exit_code, 130) << finished.stderr_text;
  EXPECT_THAT(finished.stderr_text, HasSubstr("stopped by SIGINT; wrote the rows complete so far to long.csv"));
  ExpectEveryLineComplete(File("long.csv"), 4);
}

TEST_F(CliRunTest, SigtermStopsTheSameWayAndExits143) {
  const Finished finished = InterruptOnceARowIsWritten(SIGTERM);
  EXPECT_EQ(finished.exit_code, 143) << finished.stderr_text;
  ExpectEveryLineComplete(File("long.csv"), 4);
}

// The episodes counted by each progress line on stderr so far ("episodes N, ... steps/s ...").
std::vector<long> ProgressEpisodes(const std::string& stderr_text) {
  static const std::regex kLine(R"(episodes (\d+))");
  std::vector<long> counts;
  for (const std::string& line : Lines(stderr_text)) {
    std::smatch match;
    if (std::regex_search(line, match, kLine)) counts.push_back(std::stol(match[1]));
  }
  return counts;
}

// The report's rows must be episodes 1, 2, ..., n, whole; returns n.
long ExpectConsecutiveEpisodeRows(const std::string& text) {
  const std::vector<std::string> lines = Lines(text);
  EXPECT_FALSE(text.empty() || text.back() != '\n') << "the last row is cut";
  EXPECT_FALSE(lines.empty());
  if (lines.empty()) return 0;
  EXPECT_EQ(lines[0], "episode");
  // Cells are the shortest form of a double (episode 100000 is "1e+05"), so compare the numbers.
  for (std::size_t i = 1; i < lines.size(); ++i) EXPECT_EQ(std::stod(lines[i]), static_cast<double>(i)) << "row " << i;
  return static_cast<long>(lines.size()) - 1;
}

class CliRunStopTest : public CliRunTest {
 protected:
  // Starts an unlimited grid run reporting each episode's number.
  pid_t StartUnlimitedRun() {
    return Start({"run", "--env", "grid", "--agent", "q-learning", "--episodes", "0", "--out", ".", "--report",
                  "file=long.csv,every=episode,columns=episode"});
  }

  // Waits until `lines` progress lines (one a second) are on stderr and returns their counts;
  // kills the run and fails if it exits first or 30 s pass.
  std::vector<long> WaitForProgressLines(pid_t pid, std::size_t lines) {
    for (int polls = 0; polls < 6000; ++polls) {
      const std::vector<long> counts = ProgressEpisodes(File("stderr.txt"));
      if (counts.size() >= lines) return counts;
      int status = 0;
      if (waitpid(pid, &status, WNOHANG) == pid) {
        ADD_FAILURE() << "rlbridge exited early: " << File("stderr.txt");
        return {};
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    ADD_FAILURE() << "fewer than " << lines << " progress lines after 30 s: " << File("stderr.txt");
    kill(pid, SIGKILL);
    Wait(pid);
    return {};
  }

  // A stop by `signal_number` keeps a row for every episode the run finished, which the progress
  // display (another observer of the same run) counts in its last line.
  void ExpectEveryRowUpToTheStop(int signal_number) {
    const pid_t pid = StartUnlimitedRun();
    ASSERT_FALSE(WaitForProgressLines(pid, 1).empty());
    kill(pid, signal_number);
    const Finished finished = Wait(pid);
    EXPECT_EQ(finished.exit_code, 128 + signal_number) << finished.stderr_text;
    const std::vector<long> counts = ProgressEpisodes(finished.stderr_text);
    ASSERT_FALSE(counts.empty());
    EXPECT_EQ(ExpectConsecutiveEpisodeRows(File("long.csv")), counts.back())
        << "rows in the report against episodes in the last progress line";
  }
};

TEST_F(CliRunStopTest, SigintKeepsARowForEveryEpisodeFinishedBeforeTheStop) { ExpectEveryRowUpToTheStop(SIGINT); }

TEST_F(CliRunStopTest, SigtermKeepsARowForEveryEpisodeFinishedBeforeTheStop) { ExpectEveryRowUpToTheStop(SIGTERM); }

TEST_F(CliRunStopTest, SigkillKeepsWholeRowsAndEveryRowOlderThanASecond) {
  const pid_t pid = StartUnlimitedRun();
  const std::vector<long> first = WaitForProgressLines(pid, 1);
  ASSERT_FALSE(first.empty());
  // Two more progress lines: the episodes the first one counted are now more than a second old.
  ASSERT_FALSE(WaitForProgressLines(pid, 3).empty());
  kill(pid, SIGKILL);
  const Finished finished = Wait(pid);
  EXPECT_EQ(finished.exit_code, 128 + SIGKILL);
  EXPECT_GE(ExpectConsecutiveEpisodeRows(File("long.csv")), first.front())
      << "a row older than a second was lost";
}

TEST_F(CliRunTest, ListShowsComponentsParametersBoundsAndReportedValues) {
  ASSERT_EQ(Run({"list"}).exit_code, 0);
  const std::string out = File("stdout.txt");
  EXPECT_THAT(out, HasSubstr("(int state, int action):"));
  EXPECT_THAT(out, HasSubstr("q-learning: tabular Q-learning"));
  EXPECT_THAT(out, HasSubstr("epsilon           double, default 0.1, in [0, 0.5]: probability"));
  EXPECT_THAT(out, HasSubstr("td: TD error of the last update"));
  EXPECT_THAT(out, HasSubstr("experiment.episodes"));
  EXPECT_THAT(out, HasSubstr("episode_return: sum of rewards of the last finished episode (once per episode)"));
}

TEST_F(CliRunTest, ListShowsTheWholeComponentLibraryAndSaysWhatIsLeftOut) {
  ASSERT_EQ(Run({"list"}).exit_code, 0);
  const std::string out = File("stdout.txt");
  for (const char* name : {"cart-pole-swing-up:", "acrobot:", "kimura-robot:", "mountain-car:", "continuous-labyrinth:",
                           "robot-weightlifting:", "triple-inverted-pendulum:", "actor-critic: neural actor-critic with a Gaussian policy"})
    EXPECT_THAT(out, HasSubstr(name));
  ASSERT_EQ(Run({"list", "--help"}).exit_code, 0);
  EXPECT_THAT(File("stdout.txt"), HasSubstr("Pinball (a port of GPL-3 code"));
}

TEST_F(CliRunTest, RunHelpDocumentsTheReportGrammarAndTheConfigSchema) {
  ASSERT_EQ(Run({"run", "--help"}).exit_code, 0);
  const std::string out = File("stdout.txt");
  EXPECT_THAT(out, HasSubstr("TRIGGER  := episode | N-episodes | step | N-steps | experiment"));
  EXPECT_THAT(out, HasSubstr("ACCUMULATOR := current (default) | mean | sum | min | max | count"));
  EXPECT_THAT(out, HasSubstr("Config file (--config FILE, JSON"));
}


// ---- Output folders: no run loses an earlier run's reports.

const std::vector<std::string> kShortRandomRun{"run", "--env", "grid", "--agent", "random", "--episodes", "3"};

std::vector<std::filesystem::path> Folders(const std::filesystem::path& parent) {
  std::vector<std::filesystem::path> folders;
  if (!std::filesystem::exists(parent)) return folders;
  for (const auto& entry : std::filesystem::directory_iterator(parent)) folders.push_back(entry.path());
  std::sort(folders.begin(), folders.end());
  return folders;
}

TEST_F(CliRunTest, EachRunWritesIntoAFreshNamedFolderPrintedAtStart) {
  const Finished first = Run(kShortRandomRun);
  ASSERT_EQ(first.exit_code, 0) << first.stderr_text;
  const Finished second = Run(kShortRandomRun);
  ASSERT_EQ(second.exit_code, 0) << second.stderr_text;

  const auto folders = Folders(directory_ / "runs");
  ASSERT_EQ(folders.size(), 2u) << "two runs, two folders";
  const std::regex name(R"(grid-random-\d{8}-\d{6}(-\d+)?)");
  for (const auto& folder : folders) {
    EXPECT_TRUE(std::regex_match(folder.filename().string(), name)) << folder;
    EXPECT_EQ(Lines(ReadAll(folder / "episodes.csv")).size(), 4u) << folder;
  }
  EXPECT_THAT(first.stderr_text, HasSubstr("writing reports to runs/grid-random-"));
  EXPECT_FALSE(std::filesystem::exists(directory_ / "episodes.csv")) << "nothing in the current folder";
}

TEST_F(CliRunTest, AnExistingReportIsKeptAndTheRunRefusedNamingTheFileAndTheFlag) {
  ASSERT_EQ(Run(With(kGridQLearning, {"--report", "file=r.csv"})).exit_code, 0);
  const std::string before = File("r.csv");
  const Finished again = Run(With(kGridQLearning, {"--seed", "9", "--report", "file=r.csv"}));
  EXPECT_EQ(again.exit_code, 2);
  EXPECT_THAT(again.stderr_text, HasSubstr("r.csv already exists"));
  EXPECT_THAT(again.stderr_text, HasSubstr("--overwrite"));
  EXPECT_EQ(File("r.csv"), before);

  const Finished overwritten = Run(With(kGridQLearning, {"--seed", "9", "--report", "file=r.csv", "--overwrite"}));
  ASSERT_EQ(overwritten.exit_code, 0) << overwritten.stderr_text;
  EXPECT_NE(File("r.csv"), before) << "--overwrite replaces it";
}

TEST_F(CliRunTest, APerRunFileOfASeriesCountsAsAnExistingReport) {
  std::ofstream(directory_ / "r-2.csv") << "kept\n";
  const Finished finished = Run(With(kGridQLearning, {"--runs", "3", "--report", "file=r.csv"}));
  EXPECT_EQ(finished.exit_code, 2);
  EXPECT_THAT(finished.stderr_text, HasSubstr("r-2.csv already exists"));
  EXPECT_EQ(File("r-2.csv"), "kept\n");
  EXPECT_FALSE(std::filesystem::exists(directory_ / "r-1.csv")) << "refused before any run";
}

TEST_F(CliRunTest, OutPutsRelativeReportsInsideTheFolderAndBadInputLeavesNoFolder) {
  ASSERT_EQ(Run(With(kShortRandomRun, {"--out", "results/a", "--report", "file=x.csv"})).exit_code, 0);
  EXPECT_EQ(Lines(File("results/a/x.csv")).size(), 4u);
  EXPECT_EQ(Run(With(kShortRandomRun, {"--agent.nothing", "1"})).exit_code, 2);
  EXPECT_TRUE(Folders(directory_ / "runs").empty()) << "a refused run makes no folder";
}

TEST_F(CliRunTest, AbsoluteReportFilesNeedNoFolderAndGetNone) {
  const std::string file = (directory_ / "abs.csv").string();
  const Finished finished = Run(With(kShortRandomRun, {"--report", "file=" + file}));
  ASSERT_EQ(finished.exit_code, 0) << finished.stderr_text;
  EXPECT_EQ(Lines(File("abs.csv")).size(), 4u);
  EXPECT_FALSE(std::filesystem::exists(directory_ / "runs")) << "no empty folder left behind";
}

TEST_F(CliRunTest, EveryLogLineOfEveryCommandHasOnePrefixFormat) {
  const Finished run = Run(kShortRandomRun);
  const Finished serve = Run({"serve-agent", "random", "--port", "1", "--connect-timeout", "0.2"});
  const std::regex prefix(R"(\[\d{4}-\d\d-\d\d \d\d:\d\d:\d\d\.\d{3}\] \[(trace|debug|info|warning|error|critical)\] .*)");
  std::size_t log_lines = 0;
  for (const std::string& text : {run.stderr_text, serve.stderr_text}) {
    for (const std::string& line : Lines(text)) {
      if (!line.starts_with("[")) continue;  // a command's own one-line error, "rlbridge serve-agent: ..."
      ++log_lines;
      EXPECT_TRUE(std::regex_match(line, prefix)) << line;
    }
  }
  EXPECT_GE(log_lines, 3u);
}


// ---- One vocabulary across commands.

TEST_F(CliRunTest, EveryHelpSaysHostAndPortAreTheCoresAddressAndWhetherTheCommandListensOrConnects) {
  for (const char* command : {"serve-agent", "serve-env", "experiment"}) {
    ASSERT_EQ(Run({command, "--help"}).exit_code, 0) << command;
    const std::string out = File("stdout.txt");
    EXPECT_THAT(out, HasSubstr("the RL-Glue core's port, which this client connects to")) << command;
    EXPECT_THAT(out, HasSubstr("--host/--port: the address of the RL-Glue core")) << command;
  }
  ASSERT_EQ(Run({"check", "--help"}).exit_code, 0);
  const std::string check = File("stdout.txt");
  EXPECT_THAT(check, HasSubstr("the core's port, where the checker listens"));
  EXPECT_THAT(check, HasSubstr("--host"));
  EXPECT_THAT(check, HasSubstr("--allow"));
  EXPECT_THAT(check, HasSubstr("--accept-timeout"));
  ASSERT_EQ(Run({"run", "--help"}).exit_code, 0);
  EXPECT_THAT(File("stdout.txt"), HasSubstr("accept_timeout (also --agent.accept-timeout) is `check --accept-timeout`"));
}

TEST_F(CliRunTest, AParameterNameMayBeSpeltWithDashesLikeAFlag) {
  const Finished dashed =
      Run({"run", "--env", "rlglue", "--env.accept-timeout", "-1", "--agent", "random", "--problem-type", "int-int"});
  EXPECT_EQ(dashed.exit_code, 2);
  EXPECT_THAT(dashed.stderr_text, HasSubstr("env.accept_timeout: -1 is outside")) << dashed.stderr_text;
}

TEST_F(CliRunTest, NamesRegisteredForSeveralProblemTypesNeedAProblemType) {
  const Finished ambiguous = Run({"run", "--env", "rlglue", "--agent", "actor-critic", "--episodes", "1"});
  EXPECT_EQ(ambiguous.exit_code, 2);
  EXPECT_THAT(ambiguous.stderr_text, HasSubstr("int-int, double-int, double-double); choose one with --problem-type"))
      << ambiguous.stderr_text;
  const Finished wrong = Run({"run", "--env", "grid", "--agent", "actor-critic", "--problem-type", "double-int"});
  EXPECT_EQ(wrong.exit_code, 2);
  EXPECT_THAT(wrong.stderr_text, HasSubstr("do not both exist for (double state, int action)")) << wrong.stderr_text;
  const Finished unknown = Run({"run", "--env", "grid", "--agent", "random", "--problem-type", "int"});
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_THAT(unknown.stderr_text, HasSubstr("expected int-int, double-int or double-double")) << unknown.stderr_text;
}

TEST_F(CliRunTest, ExperimentTakesRunsLimitsWithRunsDefaults) {
  ASSERT_EQ(Run({"experiment", "--help"}).exit_code, 0);
  const std::string out = File("stdout.txt");
  EXPECT_THAT(out, HasSubstr("--total-steps"));
  EXPECT_THAT(out, HasSubstr("default 2000"));
  EXPECT_THAT(out, HasSubstr("default 500"));
  const Finished refused = Run({"experiment", "--experiment.presentation_steps", "3"});
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_THAT(refused.stderr_text, HasSubstr("the others need a native agent, i.e. `rlbridge run`"));
}

TEST_F(CliRunTest, ListMarksTheExperimentParametersEachCommandTakes) {
  ASSERT_EQ(Run({"list"}).exit_code, 0);
  const std::string out = File("stdout.txt");
  for (const char* taken : {"experiment.episodes", "experiment.steps_per_episode", "experiment.total_steps"}) {
    const std::size_t at = out.find(std::string(taken) + " ");
    ASSERT_NE(at, std::string::npos) << taken;
    EXPECT_THAT(out.substr(at, out.find('\n', at) - at), HasSubstr("[run, experiment]")) << taken;
  }
  const std::size_t at = out.find("experiment.presentation_steps");
  ASSERT_NE(at, std::string::npos);
  EXPECT_THAT(out.substr(at, out.find('\n', at) - at), HasSubstr("[run only]"));
}

TEST_F(CliRunTest, AnUnknownServedNameListsEachNameOnce) {
  const Finished finished = Run({"serve-agent", "nothing"});
  EXPECT_EQ(finished.exit_code, 2);
  EXPECT_THAT(finished.stderr_text, HasSubstr("(acer, actor-critic, q-learning, random, rlglue, sarsa)\n"));
}

TEST_F(CliRunTest, TheConnectErrorDoesNotAssumeTheCoreIsOursAndRetriesAreQuiet) {
  const Finished finished = Run({"serve-agent", "random", "--port", "1", "--connect-timeout", "1"});
  EXPECT_EQ(finished.exit_code, 1);
  EXPECT_THAT(finished.stderr_text, HasSubstr("is an RL-Glue core (rl_glue or `rlbridge core`) listening there?\n"));
  EXPECT_EQ(finished.stderr_text.back(), '\n') << "the fatal error ends its line";
  const std::vector<std::string> lines = Lines(finished.stderr_text);
  const auto info_retries = std::count_if(lines.begin(), lines.end(), [](const std::string& line) {
    return line.find("retrying in") != std::string::npos;
  });
  EXPECT_EQ(info_retries, 1) << "only the first retry is an info line:\n" << finished.stderr_text;
  const Finished debug = Run({"--log-level", "debug", "serve-agent", "random", "--port", "1", "--connect-timeout", "1"});
  EXPECT_THAT(debug.stderr_text, HasSubstr("[debug]"));
}

}  // namespace

// ---- Gymnasium's classic control under its own ids (capitals and "-v1" in names, flags and folders).

TEST_F(CliRunTest, GymnasiumCartPoleRunsUnderItsOwnIdIntoAFolderNamedAfterIt) {
  const Finished finished = Run({"run", "--env", "CartPole-v1", "--agent", "random", "--episodes", "3",
                                 "--env.gymnasium_seed", "0", "--max-steps", "500"});
  ASSERT_EQ(finished.exit_code, 0) << finished.stderr_text;
  const auto folders = Folders(directory_ / "runs");
  ASSERT_EQ(folders.size(), 1u);
  EXPECT_TRUE(std::regex_match(folders[0].filename().string(), std::regex(R"(CartPole-v1-random-\d{8}-\d{6}(-\d+)?)")))
      << folders[0];
  const auto lines = Lines(ReadAll(folders[0] / "episodes.csv"));
  ASSERT_EQ(lines.size(), 4u);
  // A random policy drops the pole within a few dozen steps, each paid 1 (the last one too).
  const std::regex row(R"(\d+,(\d+),(\d+)(\.0+)?)");
  std::smatch match;
  ASSERT_TRUE(std::regex_match(lines[1], match, row)) << lines[1];
  EXPECT_EQ(match[1], match[2]) << "the return of CartPole-v1 is its length";
  ASSERT_EQ(Run({"list"}).exit_code, 0);
  for (const char* name : {"CartPole-v1:", "MountainCar-v0:", "MountainCarContinuous-v0:", "Acrobot-v1:", "Pendulum-v1:"})
    EXPECT_THAT(File("stdout.txt"), HasSubstr(name));
}
