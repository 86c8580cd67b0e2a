// Report triggers, accumulators, the spec grammar and the CSV file, driven by scripted event
// sequences (no experiment loop): what each row holds after a known series of steps and episodes.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "core/reported_values.h"
#include "core/reporting/accumulator.h"
#include "core/reporting/csv_report.h"
#include "core/reporting/number_format.h"
#include "core/reporting/report_spec.h"
#include "core/reporting/report_trigger.h"

namespace rlbridge {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

std::vector<std::string> ReadLines(const std::filesystem::path& path) {
  std::ifstream file(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(file, line);) lines.push_back(line);
  return lines;
}

std::string ReadAll(const std::filesystem::path& path) {
  std::ifstream file(path, std::ios::binary);
  std::stringstream text;
  text << file.rdbuf();
  return text.str();
}

// --- triggers ---------------------------------------------------------------------------------

std::vector<int> EpisodesThatFire(ReportTrigger trigger, int episodes) {
  std::vector<int> fired;
  for (int e = 1; e <= episodes; ++e) {
    trigger.StepDone();
    if (trigger.EpisodeEnded()) {
      fired.push_back(e);
      trigger.RowWritten();
    }
  }
  return fired;
}

TEST(ReportTrigger, EveryThreeEpisodesFiresAfterEpisodesThreeSixAndNine) {
  EXPECT_THAT(EpisodesThatFire(ReportTrigger({TriggerSpec::Unit::kEpisodes, 3}), 10), ElementsAre(3, 6, 9));
}

TEST(ReportTrigger, EveryEpisodeFiresAtEachEpisodeEndAndNeverOnSteps) {
  ReportTrigger trigger({TriggerSpec::Unit::kEpisodes, 1});
  EXPECT_FALSE(trigger.StepDone());
  EXPECT_TRUE(trigger.EpisodeEnded());
}

TEST(ReportTrigger, EveryFourStepsCountsStepsAcrossEpisodeBoundaries) {
  ReportTrigger trigger({TriggerSpec::Unit::kSteps, 4});
  std::vector<int> fired;
  for (int step = 1; step <= 10; ++step) {
    if (trigger.StepDone()) {
      fired.push_back(step);
      trigger.RowWritten();
    }
    if (step % 3 == 0) {
      EXPECT_FALSE(trigger.EpisodeEnded());  // episodes of 3 steps do not reset the step count
    }
  }
  EXPECT_THAT(fired, ElementsAre(4, 8));
}

TEST(ReportTrigger, AtExperimentEndFiresOnlyAtTheEnd) {
  ReportTrigger trigger(TriggerSpec{TriggerSpec::Unit::kExperiment, 1});
  for (int i = 0; i < 5; ++i) {
    EXPECT_FALSE(trigger.StepDone());
    EXPECT_FALSE(trigger.EpisodeEnded());
  }
  EXPECT_TRUE(trigger.ExperimentEnded());
}

TEST(ReportTrigger, EndFiresForATrailingPartialWindowButNotForOneAlreadyWritten) {
  ReportTrigger trigger({TriggerSpec::Unit::kEpisodes, 2});
  trigger.EpisodeEnded();
  ASSERT_TRUE(trigger.EpisodeEnded());
  trigger.RowWritten();
  EXPECT_FALSE(trigger.ExperimentEnded());
  trigger.StepDone();  // a step of an episode cut by a stop is not a whole episode
  EXPECT_FALSE(trigger.ExperimentEnded());
  trigger.EpisodeEnded();
  EXPECT_TRUE(trigger.ExperimentEnded());
}

// --- accumulators -------------------------------------------------------------------------------

TEST(SampleWindow, StatisticsSkipAbsentSamples) {
  SampleWindow window;
  for (std::optional<double> sample : {std::optional(3.0), std::optional<double>(), std::optional(-1.0), std::optional(4.0)})
    window.Add(sample);
  EXPECT_EQ(window.Statistic(Accumulator::kMean), 2.0);
  EXPECT_EQ(window.Statistic(Accumulator::kSum), 6.0);
  EXPECT_EQ(window.Statistic(Accumulator::kMin), -1.0);
  EXPECT_EQ(window.Statistic(Accumulator::kMax), 4.0);
  EXPECT_EQ(window.Statistic(Accumulator::kCount), 3.0);
}

TEST(SampleWindow, EmptyWindowHasZeroSumAndCountButNoMeanMinOrMax) {
  SampleWindow window;
  window.Add(5);
  window.Reset();
  EXPECT_EQ(window.Statistic(Accumulator::kSum), 0.0);
  EXPECT_EQ(window.Statistic(Accumulator::kCount), 0.0);
  EXPECT_EQ(window.Statistic(Accumulator::kMean), std::nullopt);
  EXPECT_EQ(window.Statistic(Accumulator::kMin), std::nullopt);
  EXPECT_EQ(window.Statistic(Accumulator::kMax), std::nullopt);
}

TEST(SampleWindow, MinAndMaxOfNegativeSamplesAreNotPinnedToZero) {
  SampleWindow window;
  window.Add(-7);
  window.Add(-2);
  EXPECT_EQ(window.Statistic(Accumulator::kMax), -2.0);
  EXPECT_EQ(window.Statistic(Accumulator::kMin), -7.0);
}

// --- number format ------------------------------------------------------------------------------

TEST(NumberFormat, ShortestRoundTripSpelling) {
  EXPECT_EQ(FormatShortest(0.1), "0.1");
  EXPECT_EQ(FormatShortest(3.0), "3");
  EXPECT_EQ(FormatShortest(-250.0), "-250");
  EXPECT_EQ(FormatShortest(1e-5), "1e-05");
  EXPECT_EQ(FormatShortest(0.1 + 0.2), "0.30000000000000004");
  EXPECT_EQ(FormatCell(std::nullopt), "");
}

// --- spec grammar -------------------------------------------------------------------------------

TEST(ReportSpec, ParsesFileTriggerAndColumnsWithSourcesAndAccumulators) {
  const ReportSpec spec =
      ParseReportSpec("file=out/returns.csv,every=10-episodes,columns=episode;episode_return:mean;agent.td_error:max;"
                      "environment.height:current");
  EXPECT_EQ(spec.file, "out/returns.csv");
  EXPECT_EQ(spec.trigger, (TriggerSpec{TriggerSpec::Unit::kEpisodes, 10}));
  EXPECT_THAT(spec.columns, ElementsAre(ColumnSpec{ReportSource::kExperiment, "episode", Accumulator::kCurrent},
                                        ColumnSpec{ReportSource::kExperiment, "episode_return", Accumulator::kMean},
                                        ColumnSpec{ReportSource::kAgent, "td_error", Accumulator::kMax},
                                        ColumnSpec{ReportSource::kEnvironment, "height", Accumulator::kCurrent}));
}

TEST(ReportSpec, TriggerSpellings) {
  EXPECT_EQ(ParseReportSpec("file=a,every=episode").trigger, (TriggerSpec{TriggerSpec::Unit::kEpisodes, 1}));
  EXPECT_EQ(ParseReportSpec("file=a,every=step").trigger, (TriggerSpec{TriggerSpec::Unit::kSteps, 1}));
  EXPECT_EQ(ParseReportSpec("file=a,every=250-steps").trigger, (TriggerSpec{TriggerSpec::Unit::kSteps, 250}));
  EXPECT_EQ(ParseReportSpec("file=a,every=experiment").trigger.unit, TriggerSpec::Unit::kExperiment);
}

TEST(ReportSpec, OnlyFileIsRequiredAndTheRestDefaultsToThePerEpisodeReport) {
  EXPECT_EQ(ParseReportSpec("file=x.csv"), DefaultReportSpec("x.csv"));
  EXPECT_EQ(DefaultReportSpec("x.csv").Spelling(),
            "file=x.csv,every=episode,columns=episode;episode_length;episode_return");
}

TEST(ReportSpec, HeadersAreTheShortestSpellingOfEachColumn) {
  EXPECT_EQ(ParseColumnSpec("experiment.episode:current").Header(), "episode");
  EXPECT_EQ(ParseColumnSpec("env.x:min").Header(), "env.x:min");
  EXPECT_EQ(ParseColumnSpec("agent.td_error:mean").Header(), "agent.td_error:mean");
}

TEST(ReportSpec, SpellingParsesBackToTheSameSpec) {
  const ReportSpec spec = ParseReportSpec("columns=agent.td_error:count;reward:sum,every=3-steps,file=r.csv");
  EXPECT_EQ(ParseReportSpec(spec.Spelling()), spec);
}

void ExpectRejected(const std::string& spec, const std::string& message_part) {
  try {
    ParseReportSpec(spec);
    ADD_FAILURE() << spec << " was accepted";
  } catch (const ReportSpecError& e) {
    EXPECT_THAT(e.what(), HasSubstr(message_part)) << spec;
  }
}

TEST(ReportSpec, ErrorsNameTheItemAndListWhatIsValid) {
  ExpectRejected("file=a,every=epsiode", "valid: episode, N-episodes, step, N-steps, experiment");
  ExpectRejected("file=a,every=0-episodes", "every=0-episodes: not a trigger");
  ExpectRejected("file=a,every=-3-steps", "not a trigger");
  ExpectRejected("file=a,columns=agent.td_error:avg", "no accumulator 'avg'; valid: current, mean, sum, min, max, count");
  ExpectRejected("file=a,columns=critic.td_error", "no source 'critic'; valid: experiment, agent, env");
  ExpectRejected("file=a,columns=episode;;reward", "column ''");
  ExpectRejected("file=a,columns=episode;episode", "column 'episode' listed twice");
  ExpectRejected("every=episode", "no file=PATH");
  ExpectRejected("file=a,file=b", "'file=' given twice");
  ExpectRejected("file=a,rows=3", "'rows=3': expected file=PATH, every=TRIGGER or columns=LIST");
}

// --- CSV report over a scripted event sequence --------------------------------------------------

// The experiment's and the agent's values as plain variables the test script sets between events.
class ScriptedSources {
 public:
  ScriptedSources() {
    experiment.Publish("episode", "", [this] { return std::optional(double(episode)); }, ValueCadence::kEpisode);
    experiment.Publish("episode_return", "", [this] { return episode_return; }, ValueCadence::kEpisode);
    experiment.Publish("reward", "", [this] { return reward; });
    agent.Publish("td_error", "", [this] { return td_error; });
  }
  ReportSources Sources() const { return {experiment, agent, environment, "scripted", "none"}; }

  int episode = 1;
  std::optional<double> episode_return;
  std::optional<double> reward;
  std::optional<double> td_error;
  ReportedValues experiment, agent, environment;
};

class CsvReportTest : public ::testing::Test {
 protected:
  void SetUp() override {
    directory_ = std::filesystem::temp_directory_path() /
                 ("rlbridge-reporting-" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    std::filesystem::remove_all(directory_);
    std::filesystem::create_directories(directory_);
  }
  void TearDown() override { std::filesystem::remove_all(directory_); }

  // One step: the loop updates the values, then raises StepDone.
  void Step(ExperimentObserver& report, double reward, std::optional<double> td_error) {
    values_.reward = reward;
    values_.td_error = td_error;
    values_.episode_return = values_.episode_return.value_or(0) + reward;  // the running return, in-episode
    report.StepDone();
  }
  void EndEpisode(ExperimentObserver& report) {
    report.EpisodeEnded();
    ++values_.episode;
    values_.episode_return.reset();
    report.EpisodeStarted();
  }

  std::filesystem::path directory_;
  ScriptedSources values_;
};

TEST_F(CsvReportTest, EachAccumulatorOverItsWindowSinceTheLastRow) {
  const auto path = directory_ / "r.csv";
  CsvReport report(ParseReportSpec("file=r.csv,every=episode,columns=episode;reward;agent.td_error:mean;"
                                   "agent.td_error:sum;agent.td_error:min;agent.td_error:max;agent.td_error:count"),
                   values_.Sources(), path);
  report.ExperimentStarted();
  report.EpisodeStarted();
  Step(report, 1, 0.5);
  Step(report, 0, std::nullopt);  // no TD error this step: skipped, not counted
  Step(report, 2, -1.5);
  EndEpisode(report);
  Step(report, 4, 2.0);
  EndEpisode(report);
  report.ExperimentEnded();
  EXPECT_THAT(ReadLines(path), ElementsAre("episode,reward,agent.td_error:mean,agent.td_error:sum,agent.td_error:min,"
                                           "agent.td_error:max,agent.td_error:count",
                                           "1,2,-0.5,-1,-1.5,0.5,2",  //
                                           "2,4,2,2,2,2,1"));
}

TEST_F(CsvReportTest, AnAbsentValueIsAnEmptyCellAndAnEmptyWindowHasNoMean) {
  const auto path = directory_ / "r.csv";
  CsvReport report(ParseReportSpec("file=r.csv,columns=agent.td_error;agent.td_error:mean;agent.td_error:count"),
                   values_.Sources(), path);
  report.ExperimentStarted();
  Step(report, 1, std::nullopt);
  EndEpisode(report);
  report.ExperimentEnded();
  EXPECT_THAT(ReadLines(path), ElementsAre("agent.td_error,agent.td_error:mean,agent.td_error:count", ",,0"));
}

TEST_F(CsvReportTest, EpisodeValuesAreSampledOncePerEpisodeNotPerStep) {
  const auto path = directory_ / "r.csv";
  CsvReport report(ParseReportSpec("file=r.csv,every=2-episodes,columns=episode;episode_return:mean;reward:mean"),
                   values_.Sources(), path);
  report.ExperimentStarted();
  Step(report, 1, {});
  Step(report, 3, {});  // return 4
  EndEpisode(report);
  Step(report, 10, {});  // return 10
  EndEpisode(report);
  report.ExperimentEnded();
  // (4 + 10) / 2 = 7 over two episodes; the per-step reward mean is (1 + 3 + 10) / 3.
  EXPECT_THAT(ReadLines(path), ElementsAre("episode,episode_return:mean,reward:mean", "2,7,4.666666666666667"));
}

TEST_F(CsvReportTest, StepTriggerWritesTheTrailingPartialWindowAtTheEnd) {
  const auto path = directory_ / "r.csv";
  CsvReport report(ParseReportSpec("file=r.csv,every=2-steps,columns=reward:sum;reward:count"), values_.Sources(), path);
  report.ExperimentStarted();
  for (double reward : {1.0, 2.0, 3.0, 4.0, 5.0}) Step(report, reward, {});
  report.ExperimentEnded();
  EXPECT_THAT(ReadLines(path), ElementsAre("reward:sum,reward:count", "3,2", "7,2", "5,1"));
}

TEST_F(CsvReportTest, ExperimentTriggerWritesOneRowAtTheEnd) {
  const auto path = directory_ / "r.csv";
  CsvReport report(ParseReportSpec("file=r.csv,every=experiment,columns=episode;reward:sum"), values_.Sources(), path);
  report.ExperimentStarted();
  Step(report, 1, {});
  EndEpisode(report);
  Step(report, 2, {});
  EndEpisode(report);
  EXPECT_THAT(ReadLines(path), ElementsAre("episode,reward:sum"));
  report.ExperimentEnded();
  EXPECT_THAT(ReadLines(path), ElementsAre("episode,reward:sum", "3,3"));
}

// The report's clock in the buffering tests: moved by hand.
CsvReport::Clock::time_point test_now{};
CsvReport::Clock::time_point TestNow() { return test_now; }

TEST_F(CsvReportTest, RowsAreBufferedAndReachTheFileAsWholeRowsOnceASecondHasPassed) {
  const auto path = directory_ / "r.csv";
  test_now = {};
  CsvReport report(ParseReportSpec("file=r.csv,columns=episode;episode_return"), values_.Sources(), path, &TestNow);
  report.ExperimentStarted();
  EXPECT_EQ(ReadAll(path), "episode,episode_return\n") << "the header is written at once";
  Step(report, 2, {});
  EndEpisode(report);
  Step(report, 5, {});
  EndEpisode(report);
  EXPECT_EQ(report.rows_written(), 2);
  EXPECT_EQ(ReadAll(path), "episode,episode_return\n") << "rows wait in the buffer, not a write per row";
  test_now += std::chrono::milliseconds(999);
  Step(report, 1, {});
  EndEpisode(report);
  EXPECT_EQ(ReadAll(path), "episode,episode_return\n") << "written before a second had passed";
  test_now += std::chrono::milliseconds(1);
  Step(report, 4, {});
  EndEpisode(report);  // a row written a second after the last write takes everything with it
  EXPECT_EQ(ReadAll(path), "episode,episode_return\n1,2\n2,5\n3,1\n4,4\n");
  report.ExperimentEnded();
}

TEST_F(CsvReportTest, ABufferedRowIsWrittenBySteppingAfterASecondEvenWhenNoRowFollows) {
  const auto path = directory_ / "r.csv";
  test_now = {};
  CsvReport report(ParseReportSpec("file=r.csv,columns=episode"), values_.Sources(), path, &TestNow);
  report.ExperimentStarted();
  Step(report, 1, {});
  EndEpisode(report);
  test_now += CsvReport::kFlushInterval;
  for (int i = 0; i < CsvReport::kStepsBetweenClockReads - 2; ++i) Step(report, 0, {});
  EXPECT_EQ(ReadAll(path), "episode\n") << "the clock is read only every kStepsBetweenClockReads steps";
  Step(report, 0, {});  // the 64th step since the report started
  EXPECT_EQ(ReadAll(path), "episode\n1\n") << "a long episode after a row keeps it in memory";
  report.ExperimentEnded();
}

TEST_F(CsvReportTest, EndingTheExperimentOrDestroyingTheReportWritesEveryBufferedRow) {
  test_now = {};
  const auto ended = directory_ / "ended.csv", destroyed = directory_ / "destroyed.csv";
  {
    CsvReport report(ParseReportSpec("file=ended.csv,columns=episode"), values_.Sources(), ended, &TestNow);
    report.ExperimentStarted();
    Step(report, 1, {});
    EndEpisode(report);
    report.ExperimentEnded();
    EXPECT_EQ(ReadAll(ended), "episode\n1\n");
  }
  {
    CsvReport report(ParseReportSpec("file=destroyed.csv,columns=episode"), values_.Sources(), destroyed, &TestNow);
    report.ExperimentStarted();
    Step(report, 1, {});
    EndEpisode(report);
    EXPECT_EQ(ReadAll(destroyed), "episode\n");
  }  // an experiment that threw never ends its observers
  EXPECT_EQ(ReadAll(destroyed), "episode\n2\n");
}

TEST_F(CsvReportTest, UnknownValueNamesTheSourceAndListsItsValues) {
  try {
    CsvReport report(ParseReportSpec("file=r.csv,columns=agent.td_eror:mean"), values_.Sources(), directory_ / "r.csv");
    ADD_FAILURE() << "accepted";
  } catch (const ReportSpecError& e) {
    EXPECT_STREQ(e.what(), "column 'agent.td_eror:mean': agent scripted reports no value 'td_eror'; valid: agent.td_error");
  }
}

TEST_F(CsvReportTest, ASourceWithoutValuesSaysNone) {
  EXPECT_THROW(
      {
        try {
          CsvReport report(ParseReportSpec("file=r.csv,columns=env.x"), values_.Sources(), directory_ / "r.csv");
        } catch (const ReportSpecError& e) {
          EXPECT_THAT(e.what(), HasSubstr("environment none reports no value 'x'; valid: none"));
          throw;
        }
      },
      ReportSpecError);
}

TEST_F(CsvReportTest, UnwritableFileNamesThePath) {
  const auto path = directory_ / "missing-folder" / "r.csv";
  try {
    CsvReport report(ParseReportSpec("file=r.csv,columns=episode"), values_.Sources(), path);
    ADD_FAILURE() << "accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr(path.string() + ": cannot create file"));
  }
}

}  // namespace
}  // namespace rlbridge
