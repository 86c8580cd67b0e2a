// The sweep layer without the CLI: the product of axes and explicit settings, seeds that follow the
// setting and not its position, folder names, the config file's "sweep", manifests, and the
// aggregate across settings.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "core/runs/run_manifest.h"
#include "core/runs/sweep_aggregate.h"
#include "core/runs/sweep_config.h"
#include "core/runs/sweep_plan.h"
#include "core/runs/sweep_runner.h"

namespace rlbridge {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
using Pairs = SweepParameters;

RunSettings GridQLearning() {
  RunSettings base;
  base.agent = "q-learning";
  base.environment = "grid";
  base.parameters = {{"experiment.episodes", "5"}};
  return base;
}

std::string ReadAll(const std::filesystem::path& path) {
  std::ifstream file(path, std::ios::binary);
  std::stringstream text;
  text << file.rdbuf();
  return text.str();
}

class SweepFolder : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("rlbridge-sweep-" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path dir_;
};

TEST(SweepPlan, AxesMakeTheCartesianProductTheLastAxisFastestEachWithKSeeds) {
  const SweepSpec spec{GridQLearning(),
                       {},
                       {ParseSweepAxis("agent.beta=0.1,0.5"), ParseSweepAxis("env.grid_type=simple,cichosz-phd")},
                       3,
                       7};
  const std::vector<SweepRun> runs = PlanSweep(spec);
  ASSERT_EQ(runs.size(), 12u);
  std::vector<std::string> settings;
  for (std::size_t i = 0; i < runs.size(); i += 3) settings.push_back(runs[i].setting);
  EXPECT_THAT(settings, ElementsAre("agent.beta=0.1,env.grid_type=simple", "agent.beta=0.1,env.grid_type=cichosz-phd",
                                    "agent.beta=0.5,env.grid_type=simple", "agent.beta=0.5,env.grid_type=cichosz-phd"));
  EXPECT_THAT(runs[4].parameters,
              ElementsAre(Pairs::value_type{"experiment.episodes", "5"}, Pairs::value_type{"agent.beta", "0.1"},
                          Pairs::value_type{"env.grid_type", "cichosz-phd"}));
  EXPECT_EQ(runs[4].replicate, 2);
  EXPECT_EQ(runs[4].folder, std::filesystem::path(runs[4].setting) / ("seed-" + std::to_string(runs[4].seed)));
  std::set<std::uint64_t> seeds;
  for (const SweepRun& run : runs) seeds.insert(run.seed);
  EXPECT_EQ(seeds.size(), 12u) << "every run has its own seed";
}

TEST(SweepPlan, ExplicitSettingsAreCrossedWithTheAxes) {
  const SweepSpec spec{GridQLearning(),
                       {{{"agent.beta", "0.2"}}, {{"agent.beta", "0.4"}, {"agent.epsilon", "0.05"}}},
                       {ParseSweepAxis("env.grid_type=simple,cichosz-phd")},
                       1,
                       0};
  const std::vector<SweepRun> runs = PlanSweep(spec);
  ASSERT_EQ(runs.size(), 4u);
  EXPECT_EQ(runs[2].setting, "agent.beta=0.4,agent.epsilon=0.05,env.grid_type=simple");
}

TEST(SweepPlan, ASeedFollowsTheSettingNotItsPlaceInTheSweep) {
  const auto seed_of = [](const std::vector<SweepRun>& runs, const std::string& setting, int replicate) {
    for (const SweepRun& run : runs)
      if (run.setting == setting && run.replicate == replicate) return run.seed;
    ADD_FAILURE() << setting << " not in the sweep";
    return std::uint64_t{0};
  };
  const auto small = PlanSweep({GridQLearning(), {}, {ParseSweepAxis("agent.beta=0.1,0.5")}, 2, 7});
  const auto large = PlanSweep({GridQLearning(), {}, {ParseSweepAxis("agent.beta=0.05,0.5,0.1")}, 2, 7});
  EXPECT_EQ(seed_of(small, "agent.beta=0.5", 2), seed_of(large, "agent.beta=0.5", 2));
  EXPECT_EQ(seed_of(small, "agent.beta=0.1", 1), seed_of(large, "agent.beta=0.1", 1));
  const auto other_master = PlanSweep({GridQLearning(), {}, {ParseSweepAxis("agent.beta=0.1,0.5")}, 2, 8});
  EXPECT_NE(seed_of(small, "agent.beta=0.5", 2), seed_of(other_master, "agent.beta=0.5", 2));
}

TEST(SweepPlan, TheSeedHashIsStableAndIgnoresParameterOrder) {
  // The documented hash, computed independently (FNV-1a of the lines, then splitmix64 with the master
  // seed and replicate): a later rlbridge must find the same seeds and folders for the same sweep.
  EXPECT_EQ(SweepRunSeed(7, "q-learning", "grid", {{"agent.beta", "0.5"}}, 1), 14044530398649849838ULL);
  EXPECT_EQ(SweepRunSeed(7, "q-learning", "grid", {{"a.x", "1"}, {"b.y", "2"}}, 3),
            SweepRunSeed(7, "q-learning", "grid", {{"b.y", "2"}, {"a.x", "1"}}, 3));
  EXPECT_NE(SweepRunSeed(7, "q-learning", "grid", {{"agent.beta", "0.5"}}, 1),
            SweepRunSeed(7, "sarsa", "grid", {{"agent.beta", "0.5"}}, 1));
}

// The README's promise: the seed follows the fully resolved parameters, so a sweep whose base
// differs (more episodes, another fixed parameter) gives the same setting other seeds.
TEST(SweepPlan, ASeedFollowsTheBaseParametersTooNotOnlyTheVariedOnes) {
  const SweepAxis beta = ParseSweepAxis("agent.beta=0.1,0.5");
  RunSettings longer = GridQLearning();
  longer.parameters = {{"experiment.episodes", "6"}};
  const auto five = PlanSweep({GridQLearning(), {}, {beta}, 1, 7});
  const auto six = PlanSweep({longer, {}, {beta}, 1, 7});
  ASSERT_EQ(five.size(), six.size());
  for (std::size_t i = 0; i < five.size(); ++i) {
    EXPECT_EQ(five[i].setting, six[i].setting);
    EXPECT_NE(five[i].seed, six[i].seed) << five[i].setting << ": the seed ignores experiment.episodes";
    EXPECT_EQ(five[i].seed, SweepRunSeed(7, "q-learning", "grid", five[i].parameters, five[i].replicate));
  }
}

TEST(SweepPlan, BadAxesAndDuplicateSettingsAreRefusedWithTheReason) {
  EXPECT_THAT([] { ParseSweepAxis("agent.beta"); }, ::testing::ThrowsMessage<SweepError>(HasSubstr("PATH=V1,V2")));
  EXPECT_THAT([] { ParseSweepAxis("agent.beta=0.1,,0.2"); },
              ::testing::ThrowsMessage<SweepError>(HasSubstr("empty value")));
  EXPECT_THAT([] { ParseSweepAxis("agent.beta=0.1,0.1"); }, ::testing::ThrowsMessage<SweepError>(HasSubstr("twice")));
  EXPECT_THAT(
      [] {
        PlanSweep({GridQLearning(), {{{"agent.beta", "0.1"}}, {{"agent.beta", "0.1"}}}, {}, 1, 0});
      },
      ::testing::ThrowsMessage<SweepError>(HasSubstr("appears twice")));
  EXPECT_THAT(
      [] {
        PlanSweep({GridQLearning(), {}, {ParseSweepAxis("a.x=1,2,3,4,5,6,7,8,9,10")}, 200'000, 0});
      },
      ::testing::ThrowsMessage<SweepError>(HasSubstr("split it")));
}

TEST(SweepPlan, SettingNamesAreFolderSafeAndLongOnesStayDistinct) {
  EXPECT_EQ(SettingName({}), "base");
  EXPECT_EQ(SettingName({{"agent.policy", "a/b c"}}), "agent.policy=a_b_c");
  const std::string long_value(300, 'x');
  const std::string a = SettingName({{"agent.name", long_value + "a"}});
  const std::string b = SettingName({{"agent.name", long_value + "b"}});
  EXPECT_LE(a.size(), 120u);
  EXPECT_NE(a, b);
}

TEST(SweepConfigFile, SweepKeyGivesSettingsAndValuesAndTheRestIsTheRunConfig) {
  const SweepConfig config = ParseSweepConfig(
      R"({"env": "grid", "agent": {"name": "q-learning", "epsilon": 0.05}, "experiment": {"episodes": 5, "runs": 3},
          "sweep": {"settings": [{"agent.beta": 0.1}, {"agent.beta": 0.5, "agent.epsilon": 0.2}],
                    "values": {"env.grid_type": ["simple", "cichosz-phd"]}}})",
      "sweep.json");
  EXPECT_EQ(config.run.agent, "q-learning");
  EXPECT_EQ(config.run.runs, 3);
  ASSERT_EQ(config.settings.size(), 2u);
  EXPECT_THAT(config.settings[1],
              ElementsAre(Pairs::value_type{"agent.beta", "0.5"}, Pairs::value_type{"agent.epsilon", "0.2"}));
  ASSERT_EQ(config.axes.size(), 1u);
  EXPECT_THAT(config.axes[0].values, ElementsAre("simple", "cichosz-phd"));
  EXPECT_THAT([] { ParseSweepConfig(R"({"sweep": {"grid": []}})", "f.json"); },
              ::testing::ThrowsMessage<RunSettingsError>(HasSubstr("f.json: sweep.grid: unknown key")));
  EXPECT_THAT([] { ParseSweepConfig(R"({"sweep": {"values": {"agent.beta": []}}})", "f.json"); },
              ::testing::ThrowsMessage<RunSettingsError>(HasSubstr("non-empty array")));
}

TEST_F(SweepFolder, AManifestIsCompleteOnlyWhenWrittenWholeWithStatusComplete) {
  EXPECT_FALSE(RunIsComplete(dir_)) << "no manifest";
  std::ofstream(dir_ / (std::string(kManifestFile) + ".tmp")) << R"({"status": "complete")";  // killed mid-write
  EXPECT_FALSE(RunIsComplete(dir_)) << "a temporary file is not a manifest";
  std::ofstream(dir_ / kManifestFile) << R"({"status": "comp)";  // a torn file (never written so, but be safe)
  EXPECT_FALSE(RunIsComplete(dir_));
  RunManifest manifest;
  manifest.status = "failed";
  manifest.exit_status = 1;
  manifest.parameters = {{"agent.beta", "0.5"}, {"agent.alpha_decay", "1"}};
  manifest.seed = 18446744073709551615ULL;
  WriteManifest(dir_, manifest);
  EXPECT_FALSE(RunIsComplete(dir_));
  manifest.status = "complete";
  manifest.exit_status = 0;
  WriteManifest(dir_, manifest);
  EXPECT_TRUE(RunIsComplete(dir_));
  EXPECT_FALSE(std::filesystem::exists(dir_ / (std::string(kManifestFile) + ".tmp")));
  const auto back = ReadManifest(dir_);
  ASSERT_TRUE(back);
  EXPECT_EQ(back->seed, manifest.seed);
  EXPECT_EQ(back->parameters, manifest.parameters) << "parameters keep their order";
}

SweepFile SmallSweep(int runs) {
  SweepFile sweep{GridQLearning(), PlanSweep({GridQLearning(), {}, {ParseSweepAxis("agent.beta=0.1,0.5")}, runs, 3})};
  sweep.base.reports = {"file=returns.csv,every=episode,columns=episode;episode_return"};
  return sweep;
}

TEST_F(SweepFolder, RunningASweepAgainSkipsCompleteRunsAndRedoesTheRest) {
  const SweepFile sweep = SmallSweep(2);
  WriteSweepFile(dir_, sweep);
  const std::vector<std::size_t> all{0, 1, 2, 3};
  SweepBatch first = RunSweepRuns(sweep, dir_, all, 2, {"v", "c", "h"});
  EXPECT_THAT(first.completed, ElementsAre(0, 1, 2, 3));
  const std::string kept = ReadAll(dir_ / sweep.runs[1].folder / kManifestFile);
  std::filesystem::remove(dir_ / sweep.runs[2].folder / kManifestFile);  // as if killed before the end
  EXPECT_THAT(IncompleteRuns(sweep, dir_), ElementsAre(2));
  SweepBatch second = RunSweepRuns(sweep, dir_, all, 2, {"v", "c", "h"});
  EXPECT_THAT(second.completed, ElementsAre(2));
  EXPECT_EQ(second.skipped.size(), 3u);
  EXPECT_EQ(ReadAll(dir_ / sweep.runs[1].folder / kManifestFile), kept) << "a complete run is not run again";
  EXPECT_TRUE(IncompleteRuns(sweep, dir_).empty());
}

TEST_F(SweepFolder, ASweepFileReadsBackAsTheSamePlan) {
  const SweepFile sweep = SmallSweep(2);
  WriteSweepFile(dir_, sweep);
  EXPECT_EQ(SweepFileText(ReadSweepFile(dir_)), SweepFileText(sweep));
  std::ofstream(dir_ / kSweepFile) << R"({"agent": "q"})";
  EXPECT_THAT([&] { ReadSweepFile(dir_); },
              ::testing::ThrowsMessage<std::runtime_error>(HasSubstr("not a sweep plan")));
}

TEST_F(SweepFolder, CheckSweepSettingsNamesTheSettingWithABadParameter) {
  SweepFile sweep{GridQLearning(), PlanSweep({GridQLearning(), {}, {ParseSweepAxis("agent.betta=0.1,0.5")}, 1, 0})};
  EXPECT_THAT([&] { CheckSweepSettings(sweep); }, ::testing::ThrowsMessage<std::invalid_argument>(
                                                      HasSubstr("setting agent.betta=0.1: no parameter 'betta'")));
}

TEST_F(SweepFolder, AggregateWritesPerSettingTablesAndASummaryMarkingTheBestPerEnvironmentAndListsUnfinishedRuns) {
  const SweepFile sweep = SmallSweep(3);
  WriteSweepFile(dir_, sweep);
  std::vector<std::size_t> all(sweep.runs.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
  RunSweepRuns(sweep, dir_, all, 2, {"v", "c", "h"});
  std::filesystem::remove(dir_ / sweep.runs[5].folder / kManifestFile);
  const SweepAggregateResult result = AggregateSweep(dir_);
  EXPECT_EQ(result.metric, "episode_return");
  ASSERT_EQ(result.settings.size(), 2u);
  EXPECT_EQ(result.settings[0].complete, 3);
  EXPECT_EQ(result.settings[1].complete, 2);
  EXPECT_EQ(result.settings[1].planned, 3);
  EXPECT_NE(result.settings[0].best, result.settings[1].best) << "one environment (grid), one best setting";
  const SettingScore& best = result.settings[0].best ? result.settings[0] : result.settings[1];
  const SettingScore& other = result.settings[0].best ? result.settings[1] : result.settings[0];
  EXPECT_GT(*best.score.mean, *other.score.mean);
  ASSERT_EQ(result.unfinished.size(), 1u);
  EXPECT_EQ(result.unfinished[0].folder, sweep.runs[5].folder);
  EXPECT_EQ(result.unfinished[0].status, "missing");
  EXPECT_EQ(result.unfinished[0].log, dir_ / sweep.runs[5].folder / kRunLogFile);
  EXPECT_TRUE(std::filesystem::exists(dir_ / "agent.beta=0.1" / "returns-aggregate.csv"));
  EXPECT_TRUE(std::filesystem::exists(dir_ / "agent.beta=0.5" / "returns-aggregate.tex"));
  const std::string summary = ReadAll(dir_ / "summary.csv");
  EXPECT_THAT(summary, HasSubstr("environment,setting,planned,complete,mean(episode_return)"));
  EXPECT_THAT(summary, HasSubstr("\"grid\",\"agent.beta=0.5\",3,2,"));
  EXPECT_THAT(ReadAll(dir_ / "summary.tex"), HasSubstr("\\textbf{"));
  const SweepAggregateResult minimized = AggregateSweep(dir_, {.report = "", .metric = "", .minimize = true});
  EXPECT_EQ(minimized.settings[0].best, !result.settings[0].best);
  EXPECT_THAT([&] { AggregateSweep(dir_, {.report = "", .metric = "nope", .minimize = false}); },
              ::testing::ThrowsMessage<AggregateError>(HasSubstr("no such column")));
}

// A run's score is its metric's mean over the rows that have a value: an evaluation column written
// every third episode must not count the empty cells between as zeros.
TEST_F(SweepFolder, ARunsScoreAveragesOnlyTheRowsWhereTheMetricHasAValue) {
  SweepFile sweep{GridQLearning(), PlanSweep({GridQLearning(), {}, {}, 1, 3})};
  sweep.base.reports = {"file=eval.csv,every=episode,columns=episode;evaluation"};
  WriteSweepFile(dir_, sweep);
  ASSERT_EQ(sweep.runs.size(), 1u);
  const std::filesystem::path run = dir_ / sweep.runs[0].folder;
  std::filesystem::create_directories(run);
  std::ofstream(run / "eval.csv") << "episode,evaluation\n1,\n2,\n3,4\n4,\n5,\n6,8\n";
  RunManifest manifest;
  manifest.status = "complete";
  WriteManifest(run, manifest);
  const SweepAggregateResult result = AggregateSweep(dir_, {.report = "", .metric = "evaluation", .minimize = false});
  ASSERT_EQ(result.settings.size(), 1u);
  ASSERT_TRUE(result.settings[0].score.mean);
  EXPECT_DOUBLE_EQ(*result.settings[0].score.mean, 6) << "(4 + 8) / 2, not (4 + 8) / 6";
}

// A sweep still being written: one run done, one writing its reports (its manifest says running,
// its CSV ends mid-row), one not started. Only the complete run is read; the other two are pending.
TEST_F(SweepFolder, AggregateWhileRunsAreStillWrittenReadsOnlyCompleteRunsAndCountsThePending) {
  const SweepFile sweep = SmallSweep(2);
  WriteSweepFile(dir_, sweep);
  const std::vector<std::size_t> first{0};
  RunSweepRuns(sweep, dir_, first, 1, {"v", "c", "h"});
  const std::filesystem::path writing = dir_ / sweep.runs[1].folder;
  std::filesystem::create_directories(writing);
  std::ofstream(writing / "returns.csv") << "episode,episode_return\n1,-30\n2,-2";  // mid-row
  RunManifest running;
  running.status = "running";
  WriteManifest(writing, running);
  const SweepAggregateResult result = AggregateSweep(dir_);
  EXPECT_EQ(result.pending, 3) << "run 1 running, runs 2 and 3 never started";
  ASSERT_EQ(result.unfinished.size(), 3u);
  EXPECT_EQ(result.unfinished[0].folder, sweep.runs[1].folder);
  EXPECT_EQ(result.unfinished[0].status, "running");
  EXPECT_EQ(result.settings[0].complete, 1);
  EXPECT_EQ(result.settings[0].score.count, 1) << "the running run's rows are not read";
}

// While a run runs its manifest says so; when it ends, it says how.
TEST_F(SweepFolder, ARunsManifestSaysRunningUntilItEnds) {
  const SweepFile sweep = SmallSweep(1);
  WriteSweepFile(dir_, sweep);
  std::string seen;
  const std::vector<std::size_t> first{0};
  RunSweepRuns(sweep, dir_, first, 1, {"v", "c", "h"}, [&] {
    if (const auto manifest = ReadManifest(dir_ / sweep.runs[0].folder); seen.empty() && manifest)
      seen = manifest->status;  // polled between steps, so while the run runs
    return false;
  });
  EXPECT_EQ(seen, "running");
  EXPECT_EQ(ReadManifest(dir_ / sweep.runs[0].folder)->status, "complete");
}

}  // namespace
}  // namespace rlbridge
