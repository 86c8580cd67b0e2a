// `rlbridge sweep` and `rlbridge aggregate` as a user meets them: the built binary in a temporary
// folder, judged by exit codes, stderr, stdout and the files left. The real-Slurm run is
// tests/slurm/slurm_sweep_test.sh; here the Slurm launcher is seen through --dry-run.
#include <fcntl.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/support/spawned_program.h"
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace {

namespace fs = std::filesystem;
using rlbridge::testing::Finished;
using rlbridge::testing::ReadAll;
using rlbridge::testing::Spawn;
using rlbridge::testing::WaitFor;
using ::testing::HasSubstr;
using ::testing::Not;



class CliSweepTest : public ::testing::Test {
 protected:
  void SetUp() override {
    directory_ = fs::temp_directory_path() /
                 ("rlbridge-sweep-cli-" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(directory_);
    fs::create_directories(directory_);
  }
  void TearDown() override { fs::remove_all(directory_); }

  pid_t Start(const std::string& program, const std::vector<std::string>& args) {
    return Spawn(program, args, directory_, directory_);
  }

  Finished Wait(pid_t pid) { return WaitFor(pid, directory_); }

  Finished Rlbridge(const std::vector<std::string>& args) { return Wait(Start(RLBRIDGE_BINARY, args)); }

  // Every manifest under the sweep folder: run folder -> text.
  std::map<fs::path, std::string> Manifests(const fs::path& sweep) {
    std::map<fs::path, std::string> manifests;
    if (!fs::exists(directory_ / sweep)) return manifests;
    for (const auto& entry : fs::recursive_directory_iterator(directory_ / sweep))
      if (entry.path().filename() == "manifest.json") manifests[entry.path().parent_path()] = ReadAll(entry.path());
    return manifests;
  }

  fs::path directory_;
};

// 2 settings x 2 seeds, short runs.
std::vector<std::string> SmallSweep(const std::string& out, std::vector<std::string> more = {}) {
  std::vector<std::string> args{"sweep",  "--agent", "q-learning", "--env", "grid",    "--episodes",         "15",
                                "--seed", "5",       "--runs",     "2",     "--sweep", "agent.beta=0.1,0.5", "--out",
                                out};
  args.insert(args.end(), more.begin(), more.end());
  return args;
}

TEST_F(CliSweepTest, ARunRepeatedAloneWithItsManifestsCommandGivesTheSameBytes) {
  ASSERT_EQ(Rlbridge(SmallSweep("s")).exit_code, 0) << ReadAll(directory_ / "stderr.txt");
  const auto manifests = Manifests("s");
  ASSERT_EQ(manifests.size(), 4u);
  const auto& [folder, manifest] = *std::next(manifests.begin(), 3);
  std::smatch rerun;
  ASSERT_TRUE(std::regex_search(manifest, rerun, std::regex("\"rerun\": \"rlbridge (run [^\"]*) OUT\"")));
  // The command as a shell would split it (the sweep quotes only words that need it; these do not).
  std::vector<std::string> args;
  std::istringstream words(rerun[1].str());
  for (std::string word; words >> word;) args.push_back(word);
  args.push_back("alone");
  const Finished alone = Rlbridge(args);
  ASSERT_EQ(alone.exit_code, 0) << alone.stderr_text;
  const std::string in_sweep = ReadAll(folder / "episodes.csv");
  EXPECT_GT(in_sweep.size(), 100u);
  EXPECT_EQ(ReadAll(directory_ / "alone" / "episodes.csv"), in_sweep);
}

TEST_F(CliSweepTest, ASweepKilledMidwayRunsOnlyTheMissingRunsWhenRestarted) {
  const std::vector<std::string> sweep{"sweep",  "--agent", "q-learning", "--env", "grid",  "--episodes", "3000",
                                       "--runs", "6",       "--jobs",     "1",     "--out", "k"};
  const pid_t pid = Start(RLBRIDGE_BINARY, sweep);
  // Readiness, not a delay: poll until two runs have complete manifests, then SIGKILL (no clean-up).
  const auto complete_manifests = [&] {
    auto manifests = Manifests("k");
    std::erase_if(manifests, [](const auto& entry) { return entry.second.find("\"status\": \"complete\"") == std::string::npos; });
    return manifests;
  };
  for (;;) {
    if (complete_manifests().size() >= 2) break;
    int status = 0;
    ASSERT_NE(waitpid(pid, &status, WNOHANG), pid) << "the sweep ended before it could be killed";
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  kill(pid, SIGKILL);
  EXPECT_EQ(Wait(pid).exit_code, 128 + SIGKILL);
  const auto before = complete_manifests();  // the run that was running says so, or stopped
  ASSERT_GE(before.size(), 2u);
  ASSERT_LT(before.size(), 6u) << "every run finished before the kill; the test proves nothing";

  const Finished restart = Rlbridge(sweep);
  ASSERT_EQ(restart.exit_code, 0) << restart.stderr_text;
  EXPECT_THAT(restart.stderr_text, HasSubstr(std::to_string(6 - before.size()) + " runs done now, " +
                                             std::to_string(before.size()) + " complete before, 0 failed"));
  const auto after = Manifests("k");
  EXPECT_EQ(after.size(), 6u);
  for (const auto& [folder, text] : before) EXPECT_EQ(after.at(folder), text) << "a complete run ran again: " << folder;
}

TEST_F(CliSweepTest, AggregateListsUnfinishedRunsWithTheirLogAndMarksTheBestSetting) {
  ASSERT_EQ(Rlbridge(SmallSweep("s")).exit_code, 0);
  const fs::path victim = Manifests("s").begin()->first;
  fs::remove(victim / "manifest.json");
  const Finished aggregate = Rlbridge({"aggregate", "s"});
  EXPECT_EQ(aggregate.exit_code, 1);
  EXPECT_THAT(aggregate.stderr_text, HasSubstr(fs::relative(victim, directory_ / "s").string() + " missing"));
  EXPECT_THAT(aggregate.stderr_text,
              HasSubstr("log s/" + fs::relative(victim, directory_ / "s").string() + "/run.log"));
  EXPECT_THAT(aggregate.stdout_text, HasSubstr("score: mean of episode_return"));
  EXPECT_TRUE(std::regex_search(aggregate.stdout_text, std::regex("\\* grid  agent\\.beta=0\\.[15]  [12]/2 runs")))
      << aggregate.stdout_text;
  EXPECT_THAT(ReadAll(directory_ / "s" / "summary.csv"), HasSubstr(",best\n"));
  EXPECT_TRUE(fs::exists(directory_ / "s" / "agent.beta=0.1" / "episodes-aggregate.tex"));
}

// A sweep still being written (here: one run done, the rest not yet): aggregate reads the complete
// run, says how many are pending, and exits 1 (not all complete).
TEST_F(CliSweepTest, AggregateOverASweepStillBeingWrittenSaysHowManyRunsArePending) {
  ASSERT_EQ(Rlbridge(SmallSweep("s", {"--launcher", "slurm", "--dry-run"})).exit_code, 0);
  ASSERT_EQ(Rlbridge({"sweep-task", "s", "--task", "0"}).exit_code, 0);
  const Finished aggregate = Rlbridge({"aggregate", "s"});
  EXPECT_EQ(aggregate.exit_code, 1);
  EXPECT_THAT(aggregate.stderr_text, HasSubstr("rlbridge aggregate: 3 of 4 runs pending"));
  EXPECT_THAT(aggregate.stderr_text, HasSubstr("aggregated the 1 complete"));
  EXPECT_TRUE(std::regex_search(aggregate.stdout_text, std::regex("grid  agent\\.beta=0\\.1  1/2 runs")))
      << aggregate.stdout_text;
}

TEST_F(CliSweepTest, AggregatePlotDrawsEverySettingsCurveInOnePlot) {
  ASSERT_EQ(Rlbridge(SmallSweep("s")).exit_code, 0);
  const Finished aggregate = Rlbridge({"aggregate", "s", "--plot", "settings.svg"});
  ASSERT_EQ(aggregate.exit_code, 0) << aggregate.stderr_text;
  const std::string svg = ReadAll(directory_ / "settings.svg");
  EXPECT_THAT(svg, HasSubstr("agent.beta=0.1"));
  EXPECT_THAT(svg, HasSubstr("agent.beta=0.5"));
}

TEST_F(CliSweepTest, DryRunPrintsTheArrayAndAggregateScriptsWithTheSlurmOptions) {
  const Finished dry =
      Rlbridge(SmallSweep("s", {"--launcher", "slurm", "--dry-run", "--partition", "short", "--time", "00:10:00",
                                "--cpus-per-task", "2", "--chunk", "3", "--sbatch-arg", "--mem=1G"}));
  ASSERT_EQ(dry.exit_code, 0) << dry.stderr_text;
  const std::string& out = dry.stdout_text;
  EXPECT_THAT(out, HasSubstr("#SBATCH --array=0-1\n")) << "4 runs in chunks of 3: tasks 0 and 1";
  EXPECT_THAT(out, HasSubstr("#SBATCH --partition=short\n"));
  EXPECT_THAT(out, HasSubstr("#SBATCH --time=00:10:00\n"));
  EXPECT_THAT(out, HasSubstr("#SBATCH --cpus-per-task=2\n"));
  EXPECT_THAT(out, HasSubstr("#SBATCH --mem=1G\n"));
  EXPECT_THAT(out, HasSubstr("/slurm/logs/task-%a.out\n"));
  EXPECT_THAT(out,
              HasSubstr(" sweep-task '" + (directory_ / "s").string() + "' --task \"$SLURM_ARRAY_TASK_ID\" --chunk 3"));
  EXPECT_THAT(out, HasSubstr(" aggregate '" + (directory_ / "s").string() + "'\n"));
  EXPECT_THAT(out, HasSubstr("--dependency=afterany"));
  EXPECT_THAT(out, HasSubstr("not submitted"));
  EXPECT_TRUE(Manifests("s").empty()) << "a dry run runs nothing";
}

TEST_F(CliSweepTest, ResubmittingPutsOnlyTheTasksOfFailedOrMissingRunsInTheArray) {
  ASSERT_EQ(Rlbridge(SmallSweep("s")).exit_code, 0);
  std::vector<fs::path> folders;
  for (const auto& [folder, text] : Manifests("s")) folders.push_back(folder);
  // Run order in the sweep is setting then seed; find the indices from sweep.json's folder order.
  const std::string plan = ReadAll(directory_ / "s" / "sweep.json");
  std::vector<std::pair<std::size_t, fs::path>> by_index;
  for (const fs::path& folder : folders)
    by_index.emplace_back(plan.find(fs::relative(folder, directory_ / "s").string()), folder);
  std::sort(by_index.begin(), by_index.end());
  fs::remove(by_index[1].second / "manifest.json");                            // run 1: never finished
  const std::string manifest = ReadAll(by_index[3].second / "manifest.json");  // run 3: failed
  std::ofstream(by_index[3].second / "manifest.json")
      << std::regex_replace(manifest, std::regex("\"status\": \"complete\""), "\"status\": \"failed\"");
  const Finished dry = Rlbridge(SmallSweep("s", {"--launcher", "slurm", "--dry-run"}));
  ASSERT_EQ(dry.exit_code, 0) << dry.stderr_text;
  EXPECT_THAT(dry.stdout_text, HasSubstr("#SBATCH --array=1,3\n"));
}

// A stand-in Slurm on PATH: sbatch notes each call and prints job id 4242; squeue prints the
// folder's file "queue" (what it would list) and notes its arguments.
void InstallFakeSlurm(const fs::path& bin, const fs::path& state) {
  fs::create_directories(bin);
  std::ofstream(bin / "sbatch") << "#!/bin/sh\necho \"$@\" >> '" << (state / "sbatch.calls").string()
                                << "'\necho 4242\n";
  std::ofstream(bin / "squeue") << "#!/bin/sh\necho \"$@\" >> '" << (state / "squeue.calls").string()
                                << "'\ncat '" << (state / "queue").string() << "' 2>/dev/null\nexit 0\n";
  for (const char* name : {"sbatch", "squeue"})
    fs::permissions(bin / name, fs::perms::owner_all, fs::perm_options::add);
}

std::size_t LineCount(const fs::path& file) {
  const std::string text = ReadAll(file);
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

TEST_F(CliSweepTest, ResubmittingWhileTheArrayIsStillQueuedIsRefusedNamingItsJobs) {
  InstallFakeSlurm(directory_ / "bin", directory_);
  const std::string path = std::getenv("PATH") ? std::getenv("PATH") : "/usr/bin:/bin";
  ::setenv("PATH", ((directory_ / "bin").string() + ":" + path).c_str(), 1);
  const Finished first = Rlbridge(SmallSweep("s", {"--launcher", "slurm"}));
  ASSERT_EQ(first.exit_code, 0) << first.stderr_text;
  EXPECT_THAT(first.stdout_text, HasSubstr("array 4242\n"));
  EXPECT_EQ(LineCount(directory_ / "sbatch.calls"), 2u) << "the array and the aggregate job";

  std::ofstream(directory_ / "queue") << "4242_[2-3]\n4242_1\n4242\n";  // tasks 1..3 and the aggregate wait
  const Finished again = Rlbridge(SmallSweep("s", {"--launcher", "slurm"}));
  EXPECT_EQ(again.exit_code, 2);
  EXPECT_THAT(again.stderr_text, HasSubstr("still lists its job(s) 4242_[2-3], 4242_1, 4242"));
  EXPECT_THAT(again.stderr_text, HasSubstr("run their runs twice"));
  EXPECT_EQ(LineCount(directory_ / "sbatch.calls"), 2u) << "nothing was submitted the second time";
  EXPECT_THAT(ReadAll(directory_ / "squeue.calls"), HasSubstr("--jobs=4242,4242"));

  fs::remove(directory_ / "queue");  // the array has ended: squeue lists none of its jobs
  const Finished after = Rlbridge(SmallSweep("s", {"--launcher", "slurm"}));
  ::setenv("PATH", path.c_str(), 1);
  EXPECT_EQ(after.exit_code, 0) << after.stderr_text;
  EXPECT_EQ(LineCount(directory_ / "sbatch.calls"), 4u);
}

TEST_F(CliSweepTest, ASweepTaskRunsOnlyItsChunkAndNotesItsLogInEachRun) {
  ASSERT_EQ(Rlbridge(SmallSweep("s", {"--launcher", "slurm", "--dry-run", "--chunk", "3"})).exit_code, 0);
  const Finished task = Rlbridge({"sweep-task", "s", "--task", "1", "--chunk", "3", "--log", "task-1.out"});
  ASSERT_EQ(task.exit_code, 0) << task.stderr_text;
  const auto manifests = Manifests("s");
  ASSERT_EQ(manifests.size(), 1u) << "task 1 of chunks of 3 is run 3 alone (4 runs)";
  EXPECT_THAT(ReadAll(manifests.begin()->first / "run.log"), HasSubstr("task 1 on "));
  EXPECT_THAT(ReadAll(manifests.begin()->first / "run.log"), HasSubstr("output in task-1.out"));
  const Finished aggregate = Rlbridge({"aggregate", "s"});
  EXPECT_EQ(aggregate.exit_code, 1);
  EXPECT_THAT(aggregate.stderr_text, HasSubstr("missing; no log (never started)"));
  EXPECT_EQ(Rlbridge({"sweep-task", "s", "--task", "2", "--chunk", "3"}).exit_code, 2) << "task 2 starts past run 3";
}

TEST_F(CliSweepTest, AFolderHoldingAnotherSweepIsRefusedUnlessOverwrite) {
  ASSERT_EQ(Rlbridge(SmallSweep("s")).exit_code, 0);
  std::vector<std::string> other = SmallSweep("s");
  other[8] = "6";  // --seed 6
  const Finished refused = Rlbridge(other);
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_THAT(refused.stderr_text, HasSubstr("holds a different sweep"));
  EXPECT_THAT(refused.stderr_text, HasSubstr("--overwrite"));
  other.push_back("--overwrite");
  EXPECT_EQ(Rlbridge(other).exit_code, 0);
  EXPECT_EQ(Manifests("s").size(), 4u) << "the old sweep's runs are gone, the new one's are there";
}

TEST_F(CliSweepTest, ABadParameterInOneSettingIsRefusedBeforeAnyFolderIsMade) {
  const Finished bad =
      Rlbridge({"sweep", "--agent", "q-learning", "--env", "grid", "--sweep", "agent.betta=0.1", "--out", "s"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_THAT(bad.stderr_text, HasSubstr("setting agent.betta=0.1: no parameter 'betta' on q-learning"));
  EXPECT_FALSE(fs::exists(directory_ / "s"));
}

}  // namespace
