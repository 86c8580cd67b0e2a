// What the plot draws, checked without gnuplot: the curves read from report and aggregate CSVs
// (columns, band, smoothing, labels), the datablocks and labels of the script handed to gnuplot,
// and every input error's message.
#include "tools/plot/curves.h"

#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/plot/plot_test_files.h"
#include "tools/plot/gnuplot_script.h"
#include "tools/plot/plot.h"
#include "tools/plot/smoothing.h"

namespace rlbridge::plot {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::Not;
using testing::kAggregate;
using testing::kReport;

class CurvesTest : public testing::PlotFilesTest {
 protected:
  PlotRequest Request(std::vector<PlotSeries> series) const {
    PlotRequest request;
    request.series = std::move(series);
    request.output = folder_ / "curve.svg";
    return request;
  }

  // The PlotError's message (fails the test if none is thrown).
  static std::string ErrorOf(const PlotRequest& request) {
    try {
      LoadCurves(request);
    } catch (const PlotError& e) {
      return e.what();
    }
    ADD_FAILURE() << "no PlotError";
    return {};
  }
};

TEST_F(CurvesTest, AReportGivesItsColumnsAsTheCurveWithoutBand) {
  const auto curves = LoadCurves(Request({{Write("episodes.csv", kReport), ""}}));
  ASSERT_EQ(curves.size(), 1u);
  EXPECT_THAT(curves[0].x, ElementsAre(1, 2, 3, 4));
  EXPECT_THAT(curves[0].y, ElementsAre(-29, -19, -11, -9));
  EXPECT_FALSE(curves[0].has_band());
  EXPECT_EQ(curves[0].label, "episodes");
}

TEST_F(CurvesTest, BinningDrawsEachBinsMeanBeforeSmoothing) {
  // kReport's returns: -29, -19, -11, -9 at episodes 1..4.
  PlotRequest request = Request({{Write("episodes.csv", kReport), ""}});
  request.bin = 3;
  auto curves = LoadCurves(request);
  EXPECT_THAT(curves[0].x, ElementsAre(2, 4));
  EXPECT_THAT(curves[0].y, ElementsAre(-59.0 / 3, -9));
  request.bin = 1;
  request.max_points = 2;  // 4 points in bins of 1, 2: pairs merge once
  curves = LoadCurves(request);
  EXPECT_THAT(curves[0].x, ElementsAre(1.5, 3.5));
  EXPECT_THAT(curves[0].y, ElementsAre(-24, -10));
  request.smoothing_window = 2;
  EXPECT_THAT(LoadCurves(request)[0].y, ElementsAre(-24, -17));
}

TEST_F(CurvesTest, AnAggregatesBandIsBinnedWithItsMean) {
  PlotRequest request = Request({{Write("episodes-aggregate.csv", kAggregate), ""}});
  const auto whole = LoadCurves(request)[0];
  request.max_points = 2;
  const auto binned = LoadCurves(request)[0];
  ASSERT_TRUE(binned.has_band());
  ASSERT_EQ(binned.half_width.size(), binned.x.size());
  EXPECT_DOUBLE_EQ(binned.half_width[0], (whole.half_width[0] + whole.half_width[1]) / 2);
}

TEST_F(CurvesTest, BinWidthsOutsideTheirRangeAreRefused) {
  PlotRequest request = Request({{Write("episodes.csv", kReport), ""}});
  request.bin = 0;
  EXPECT_THAT(ErrorOf(request), HasSubstr("bin 0: must be from 1"));
  request.bin = 1;
  request.max_points = 1;
  EXPECT_THAT(ErrorOf(request), HasSubstr("max points 1: must be 0 (no limit) or from 2"));
}

TEST_F(CurvesTest, OtherColumnsAreChosenByName) {
  PlotRequest request = Request({{Write("episodes.csv", kReport), ""}});
  request.y = "episode_length";
  EXPECT_THAT(LoadCurves(request)[0].y, ElementsAre(30, 20, 12, 10));
}

TEST_F(CurvesTest, AnAggregateGivesTheMeanWithItsConfidenceHalfWidth) {
  const auto curves = LoadCurves(Request({{Write("episodes-aggregate.csv", kAggregate), "Q"}}));
  EXPECT_THAT(curves[0].x, ElementsAre(1, 2, 3, 4));
  EXPECT_THAT(curves[0].y, ElementsAre(-29, -19, -11, -9));
  ASSERT_TRUE(curves[0].has_band());
  // The last row was reached by one run: no interval, so the band closes onto the mean.
  EXPECT_THAT(curves[0].half_width, ElementsAre(4, 2, 1, 0));
  EXPECT_EQ(curves[0].label, "Q");
}

TEST_F(CurvesTest, AnAggregateColumnCanAlsoBeNamedInFull) {
  PlotRequest request = Request({{Write("episodes-aggregate.csv", kAggregate), ""}});
  request.y = "mean(episode_return)";
  EXPECT_THAT(LoadCurves(request)[0].half_width, ElementsAre(4, 2, 1, 0));
  request.y = "std(episode_return)";  // any column, but only a mean has a band
  const auto curves = LoadCurves(request);
  EXPECT_THAT(curves[0].y, ElementsAre(2, 2, 2));
  EXPECT_FALSE(curves[0].has_band());
}

TEST_F(CurvesTest, TheCurveAndItsBandAreSmoothedAlike) {
  PlotRequest request = Request({{Write("episodes-aggregate.csv", kAggregate), ""}});
  request.smoothing_window = 2;
  const auto curves = LoadCurves(request);
  EXPECT_THAT(curves[0].x, ElementsAre(1, 2, 3, 4));  // x stays where it was
  EXPECT_THAT(curves[0].y, ElementsAre(-29, -24, -15, -10));
  EXPECT_THAT(curves[0].half_width, ElementsAre(4, 3, 1.5, 0.5));
  request.smoothing_alignment = SmoothingAlignment::kCentred;  // window 2 centred: i-1 .. i
  EXPECT_THAT(LoadCurves(request)[0].y, ElementsAre(-29, -24, -15, -10));
}

TEST_F(CurvesTest, RowsWithoutANumberAreLeftOut) {
  const auto csv = Write("gaps.csv", "episode,episode_return\n1,5\n2,\n3,nan\n4,inf\n,7\n6,8\n");
  const auto curves = LoadCurves(Request({{csv, ""}}));
  EXPECT_THAT(curves[0].x, ElementsAre(1, 6));
  EXPECT_THAT(curves[0].y, ElementsAre(5, 8));
}

TEST_F(CurvesTest, DefaultLabelsAreFileNamesWithTheFolderWhereTheyCoincide) {
  const auto q = Write("q/episodes-aggregate.csv", kAggregate);
  const auto sarsa = Write("sarsa/episodes-aggregate.csv", kAggregate);
  const auto single = Write("single.csv", kReport);
  const auto curves = LoadCurves(Request({{q, ""}, {sarsa, ""}, {single, ""}}));
  EXPECT_EQ(curves[0].label, "q/episodes-aggregate");
  EXPECT_EQ(curves[1].label, "sarsa/episodes-aggregate");
  EXPECT_EQ(curves[2].label, "single");
}

TEST_F(CurvesTest, AMissingFileIsNamed) {
  EXPECT_THAT(ErrorOf(Request({{folder_ / "absent.csv", ""}})), HasSubstr("absent.csv: no such file"));
}

TEST_F(CurvesTest, AnEmptyFileIsNamed) {
  EXPECT_THAT(ErrorOf(Request({{Write("empty.csv", ""), ""}})), HasSubstr("empty.csv: empty file"));
  EXPECT_THAT(ErrorOf(Request({{Write("header.csv", "episode,episode_return\n"), ""}})),
              HasSubstr("header.csv: a header and no rows"));
}

TEST_F(CurvesTest, AMissingColumnNamesTheColumnsThatExist) {
  PlotRequest request = Request({{Write("episodes.csv", kReport), ""}});
  request.y = "reward";
  EXPECT_THAT(ErrorOf(request), HasSubstr("episodes.csv: no column 'reward' for y; its columns: episode, "
                                          "episode_length, episode_return"));
  EXPECT_THROW(LoadCurves(request), MissingColumnError);
}

TEST_F(CurvesTest, AMissingColumnOfAnAggregateNamesTheNamesToType) {
  PlotRequest request = Request({{Write("episodes-aggregate.csv", kAggregate), ""}});
  request.x = "step";
  EXPECT_THAT(ErrorOf(request), HasSubstr("no column 'step' for x; its columns: episode, episode_length, episode_return"));
}

TEST_F(CurvesTest, AFileOverTheSizeBoundIsRefusedBeforeReading) {
  const auto csv = Write("huge.csv", kReport);
  std::filesystem::resize_file(csv, kMaxCsvBytes + 1);  // sparse: no disk used
  EXPECT_THAT(ErrorOf(Request({{csv, ""}})), HasSubstr("huge.csv: 67108865 bytes, more than the 67108864 a plot reads"));
}

TEST_F(CurvesTest, AColumnWithoutNumbersIsAnError) {
  const auto csv = Write("blank.csv", "episode,episode_return\n1,\n2,\n");
  EXPECT_THAT(ErrorOf(Request({{csv, ""}})), HasSubstr("no row has a number in both 'episode' and 'episode_return'"));
}

TEST_F(CurvesTest, AMalformedCellNamesItsLine) {
  EXPECT_THAT(ErrorOf(Request({{Write("bad.csv", "episode,episode_return\n1,2\n2,x\n"), ""}})),
              HasSubstr("bad.csv:3: 'x' is not a number"));
}

TEST_F(CurvesTest, TheNumberOfFilesAndTheWindowAreBounded) {
  EXPECT_THAT(ErrorOf(Request({})), HasSubstr("no CSV files"));
  const auto csv = Write("episodes.csv", kReport);
  EXPECT_THAT(ErrorOf(Request(std::vector<PlotSeries>(kMaxSeries + 1, {csv, ""}))), HasSubstr("at most 8 curves"));
  PlotRequest request = Request({{csv, ""}});
  request.smoothing_window = 0;
  EXPECT_THAT(ErrorOf(request), HasSubstr("smoothing window 0"));
  request.smoothing_window = kMaxSmoothingWindow + 1;
  EXPECT_THAT(ErrorOf(request), HasSubstr("smoothing window 10001"));
}

// ---- The script handed to gnuplot.

// The lines of datablock `name` ("$curve1"), between its "<< EOD" and "EOD".
std::vector<std::string> Datablock(const std::string& script, const std::string& name) {
  std::vector<std::string> lines;
  const auto start = script.find(name + " << EOD\n");
  if (start == std::string::npos) return lines;
  std::size_t line_start = script.find('\n', start) + 1;
  for (;;) {
    const auto line_end = script.find('\n', line_start);
    std::string line = script.substr(line_start, line_end - line_start);
    if (line == "EOD" || line_end == std::string::npos) return lines;
    lines.push_back(line);
    line_start = line_end + 1;
  }
}

TEST_F(CurvesTest, ScriptHasOneDatablockPerCurveWithXYAndForAnAggregateTheHalfWidth) {
  PlotRequest request = Request({{Write("episodes.csv", kReport), "single"},
                                 {Write("episodes-aggregate.csv", kAggregate), "runs"}});
  request.smoothing_window = 2;
  const auto script = GnuplotScript(request, LoadCurves(request), OutputFormat::kSvg);
  EXPECT_THAT(Datablock(script, "$curve1"), ElementsAre("1 -29", "2 -24", "3 -15", "4 -10"));
  EXPECT_THAT(Datablock(script, "$curve2"), ElementsAre("1 -29 4", "2 -24 3", "3 -15 1.5", "4 -10 0.5"));
  EXPECT_THAT(script, HasSubstr("$curve2 using 1:($2-$3):($2+$3) with filledcurves"));
  EXPECT_THAT(script, Not(HasSubstr("$curve1 using 1:($2-$3)")));
  EXPECT_THAT(script, HasSubstr("title 'single'"));
  EXPECT_THAT(script, HasSubstr("title 'runs'"));
  // Rising curves: the key goes bottom right, boxed, where they are not.
  EXPECT_THAT(script, HasSubstr("set key bottom right box lc rgb '#a0a0a0' title 'trailing average of 2'"));
  // The band is outlined in its curve's colour; whole-number episodes are ticked as such.
  EXPECT_THAT(script, HasSubstr("$curve2 using 1:($2+$3) with lines lw 0.6 lc rgb '#D55E00' notitle"));
  EXPECT_THAT(script, HasSubstr("set style fill transparent solid 0.2 noborder"));
  EXPECT_THAT(script, HasSubstr("set format x '%.0f'"));
  EXPECT_THAT(script, HasSubstr("set ylabel 'mean episode_return ± 95 % CI'"));
  EXPECT_THAT(script, HasSubstr("set output 'curve.svg'"));  // gnuplot runs in the output's folder
}

TEST_F(CurvesTest, TheKeyGoesWhereTheCurvesAreNotOrWhereTheAuthorSays) {
  PlotRequest request = Request({{Write("episodes.csv", kReport), ""}});
  request.y = "episode_length";  // 30, 20, 12, 10: falling
  EXPECT_THAT(GnuplotScript(request, LoadCurves(request), OutputFormat::kSvg), HasSubstr("set key top right box"));
  request.legend = "outside";
  EXPECT_THAT(GnuplotScript(request, LoadCurves(request), OutputFormat::kSvg), HasSubstr("set key outside right top box"));
  request.legend = "top-left";
  EXPECT_THAT(GnuplotScript(request, LoadCurves(request), OutputFormat::kSvg), HasSubstr("set key top left box"));
  request.legend = "none";
  EXPECT_THAT(GnuplotScript(request, LoadCurves(request), OutputFormat::kSvg), HasSubstr("unset key"));
  request.xlabel = "episode";
  request.ylabel = "steps to the goal";
  EXPECT_THAT(GnuplotScript(request, LoadCurves(request), OutputFormat::kSvg), HasSubstr("set ylabel 'steps to the goal'"));
  request.band_alpha = 1.5;
  EXPECT_THAT(ErrorOf(request), HasSubstr("band alpha 1.500000: must be from 0 (clear) to 1 (solid)"));
}

TEST_F(CurvesTest, ScriptQuotesUserTextSoItCannotEndTheCommand) {
  PlotRequest request = Request({{Write("episodes.csv", kReport), "it's\nset output '/etc/x'"}});
  request.title = "O'Neil";
  const auto script = GnuplotScript(request, LoadCurves(request), OutputFormat::kPng);
  EXPECT_THAT(script, HasSubstr("title 'it''s set output ''/etc/x'''"));
  EXPECT_THAT(script, HasSubstr("set title 'O''Neil'"));
  EXPECT_THAT(script, HasSubstr("set terminal pngcairo"));
}

TEST_F(CurvesTest, LatexScriptEscapesTextForLatex) {
  PlotRequest request = Request({{Write("episodes.csv", kReport), "50% of Q_learning & co"}});
  request.output = folder_ / "curve.tex";
  const auto script = GnuplotScript(request, LoadCurves(request), OutputFormat::kLatex);
  EXPECT_THAT(script, HasSubstr("set terminal cairolatex pdf"));
  EXPECT_THAT(script, HasSubstr("title '50\\% of Q\\_learning \\& co'"));
  EXPECT_THAT(script, HasSubstr("set xlabel 'episode'"));
  EXPECT_THAT(script, HasSubstr("set ylabel 'episode\\_return'"));
}

TEST(OutputFormat, FollowsTheExtensionAndNamesTheKnownOnes) {
  EXPECT_EQ(FormatOf("a/curve.svg"), OutputFormat::kSvg);
  EXPECT_EQ(FormatOf("curve.PNG"), OutputFormat::kPng);
  EXPECT_EQ(FormatOf("curve.pdf"), OutputFormat::kPdf);
  EXPECT_EQ(FormatOf("curve.tex"), OutputFormat::kLatex);
  try {
    FormatOf("curve.jpg");
    ADD_FAILURE() << "no PlotError";
  } catch (const PlotError& e) {
    EXPECT_THAT(e.what(), HasSubstr("curve.jpg: unknown plot format '.jpg'; end the file name in .svg, .png, .pdf or .tex"));
  }
}

}  // namespace
}  // namespace rlbridge::plot
