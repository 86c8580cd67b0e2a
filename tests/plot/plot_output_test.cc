// Plot through the real gnuplot: the files of each format (SVG parsed and its curves, labels and
// bands counted; PNG and PDF by their magic bytes; LaTeX's .tex with its drawing beside it), the
// same bytes for the same input, and gnuplot missing or failing as a PlotError.
#include "tools/plot/plot.h"

#include <string>
#include <thread>
#include <vector>

#include <boost/property_tree/ptree.hpp>
#include <boost/property_tree/xml_parser.hpp>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/plot/plot_test_files.h"
#include "tools/plot/gnuplot_process.h"

namespace rlbridge::plot {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;
using testing::kAggregate;
using testing::kReport;

// One drawn element of gnuplot's SVG (a <g id="gnuplot_plot_N">): its key text, and whether it is
// a filled band (a translucent polygon).
struct SvgPlotElement {
  std::string text;
  bool band = false;
};

// What lies anywhere inside one plot element (gnuplot nests its groups a few levels deep).
void Describe(const boost::property_tree::ptree& node, SvgPlotElement& element) {
  for (const auto& [name, child] : node) {
    if (name == "polygon" && child.get_optional<std::string>("<xmlattr>.fill-opacity")) element.band = true;
    if (name == "text") element.text += child.data();
    Describe(child, element);
  }
}

void CollectPlotElements(const boost::property_tree::ptree& node, std::vector<SvgPlotElement>& elements) {
  for (const auto& [name, child] : node) {
    if (name == "g" && child.get<std::string>("<xmlattr>.id", "").starts_with("gnuplot_plot_")) {
      Describe(child, elements.emplace_back());
    } else {
      CollectPlotElements(child, elements);
    }
  }
}

// Parses the SVG (a failure if it is not XML) and returns its plot elements in drawing order.
std::vector<SvgPlotElement> PlotElements(const std::filesystem::path& svg) {
  boost::property_tree::ptree tree;
  boost::property_tree::read_xml(svg.string(), tree);  // throws on malformed XML
  std::vector<SvgPlotElement> elements;
  CollectPlotElements(tree, elements);
  return elements;
}

class PlotOutputTest : public testing::PlotFilesTest {
 protected:
  PlotRequest Comparison(const std::string& output) const {
    PlotRequest request;
    request.series = {{Write("q/episodes-aggregate.csv", kAggregate), "Q-learning"},
                      {Write("sarsa/episodes-aggregate.csv", kAggregate), "SARSA"}};
    request.smoothing_window = 2;
    request.title = "grid";
    request.output = folder_ / output;
    return request;
  }

  static std::string ErrorOf(const PlotRequest& request) {
    try {
      Plot(request);
    } catch (const PlotError& e) {
      return e.what();
    }
    ADD_FAILURE() << "no PlotError";
    return {};
  }
};

TEST_F(PlotOutputTest, SvgOfAReportHasOneLabelledCurveAndNoBand) {
  PlotRequest request;
  request.series = {{Write("episodes.csv", kReport), "one run"}};
  request.output = folder_ / "curve.svg";
  Plot(request);
  const auto elements = PlotElements(request.output);
  ASSERT_EQ(elements.size(), 1u);
  EXPECT_EQ(elements[0].text, "one run");
  EXPECT_FALSE(elements[0].band);
}

TEST_F(PlotOutputTest, SvgOfAggregatesHasABandThenACurveWithItsLabelForEach) {
  const PlotRequest request = Comparison("curve.svg");
  Plot(request);
  const auto elements = PlotElements(request.output);
  // Two bands, their four edges (lines without a key entry), then the two curves.
  ASSERT_EQ(elements.size(), 8u);
  EXPECT_TRUE(elements[0].band);
  EXPECT_TRUE(elements[1].band);
  for (std::size_t edge = 2; edge < 6; ++edge) {
    EXPECT_FALSE(elements[edge].band);
    EXPECT_EQ(elements[edge].text, "");
  }
  EXPECT_EQ(elements[6].text, "Q-learning");
  EXPECT_FALSE(elements[6].band);
  EXPECT_EQ(elements[7].text, "SARSA");
  EXPECT_THAT(Read(request.output), HasSubstr("<text>grid</text>"));
  EXPECT_THAT(Read(request.output), HasSubstr("<text>trailing average of 2</text>"));
}

TEST_F(PlotOutputTest, PngAndPdfHaveTheirMagicBytes) {
  Plot(Comparison("curve.png"));
  EXPECT_THAT(Read(folder_ / "curve.png"), StartsWith("\x89PNG\r\n\x1a\n"));
  Plot(Comparison("curve.pdf"));
  EXPECT_THAT(Read(folder_ / "curve.pdf"), StartsWith("%PDF-"));
}

TEST_F(PlotOutputTest, LatexWritesThePictureAndItsDrawingBesideIt) {
  std::filesystem::create_directories(folder_ / "figures");
  Plot(Comparison("figures/curve.tex"));
  const std::string tex = Read(folder_ / "figures/curve.tex");
  EXPECT_THAT(tex, HasSubstr("\\begin{picture}"));
  // By its name alone, so that the .tex works wherever the paper keeps its figures.
  EXPECT_THAT(tex, HasSubstr("\\includegraphics[width={360.00bp},height={225.00bp}]{curve}"));
  EXPECT_THAT(tex, HasSubstr("Q-learning"));
  EXPECT_THAT(tex, HasSubstr("episode\\_return"));
  EXPECT_THAT(Read(folder_ / "figures/curve.pdf"), StartsWith("%PDF-"));
}

TEST_F(PlotOutputTest, TheSameInputGivesTheSameBytesInEveryFormat) {
  for (const std::string extension : {".svg", ".png", ".pdf", ".tex"}) {
    // The .tex's drawing is first.pdf again: replacing the .pdf format's is meant here.
    PlotRequest first_request = Comparison("first" + extension), second_request = Comparison("second" + extension);
    first_request.overwrite = second_request.overwrite = true;
    Plot(first_request);
    Plot(second_request);
    const std::string first = Read(folder_ / ("first" + extension));
    ASSERT_FALSE(first.empty()) << extension;
    if (extension == ".tex") {
      // The .tex names its drawing; the drawings must match byte for byte.
      EXPECT_EQ(Read(folder_ / "first.pdf"), Read(folder_ / "second.pdf"));
      continue;
    }
    EXPECT_EQ(first, Read(folder_ / ("second" + extension))) << extension << " differs between two identical plots";
  }
}

TEST_F(PlotOutputTest, PlotsFromSeveralThreadsAtOnceEachComeOutWhole) {
  // The web UI draws for several browser tabs at once.
  constexpr int kThreads = 4;
  const PlotRequest alone = Comparison("alone.svg");  // writes the CSVs, which the threads then only read
  std::vector<std::string> errors(kThreads);
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t) {
    threads.emplace_back([&, t] {
      PlotRequest request = alone;
      request.output = folder_ / ("thread-" + std::to_string(t) + ".svg");
      try {
        Plot(request);
      } catch (const PlotError& e) {
        errors[t] = e.what();
      }
    });
  }
  for (auto& thread : threads) thread.join();
  Plot(alone);
  const std::string expected = Read(alone.output);
  for (int t = 0; t < kThreads; ++t) {
    EXPECT_EQ(errors[t], "") << "thread " << t;
    EXPECT_EQ(Read(folder_ / ("thread-" + std::to_string(t) + ".svg")), expected) << "thread " << t;
  }
}

TEST_F(PlotOutputTest, PdfCarriesAFixedCreationDate) {
  Plot(Comparison("curve.pdf"));
  EXPECT_THAT(Read(folder_ / "curve.pdf"), HasSubstr("/CreationDate (D:19700101000000"));
}

TEST_F(PlotOutputTest, TheKeptScriptDrawsTheSamePlotWhenRunAgain) {
  PlotRequest request = Comparison("curve.svg");
  request.script = folder_ / "curve.gp";
  Plot(request);
  const std::string first = Read(request.output);
  std::filesystem::remove(request.output);
  // The kept script alone, run by gnuplot in the output's folder as an author would.
  RunGnuplot("gnuplot", Read(request.script), folder_);
  EXPECT_EQ(Read(request.output), first);
}

TEST_F(PlotOutputTest, AnExistingPlotIsReplacedOnlyWithOverwrite) {
  Write("curve.svg", "old");
  PlotRequest request = Comparison("curve.svg");
  EXPECT_THAT(ErrorOf(request), HasSubstr("curve.svg exists; give --overwrite to replace it"));
  EXPECT_EQ(Read(folder_ / "curve.svg"), "old");
  request.overwrite = true;
  Plot(request);
  EXPECT_THAT(Read(folder_ / "curve.svg"), StartsWith("<?xml"));
}

TEST_F(PlotOutputTest, ATexsExistingDrawingIsNotReplacedWithoutOverwrite) {
  Write("fig.pdf", "my own figure");
  EXPECT_THAT(ErrorOf(Comparison("fig.tex")), HasSubstr("fig.pdf exists; give --overwrite"));
  EXPECT_EQ(Read(folder_ / "fig.pdf"), "my own figure");
  EXPECT_FALSE(std::filesystem::exists(folder_ / "fig.tex"));
}

TEST_F(PlotOutputTest, AMissingOutputFolderIsAnErrorNotMadeSilently) {
  EXPECT_THAT(ErrorOf(Comparison("missing/dir/x.png")), HasSubstr("no such folder for x.png; make it first"));
  EXPECT_FALSE(std::filesystem::exists(folder_ / "missing"));
}

TEST_F(PlotOutputTest, LabelsAndTheKeyPlaceAreTheAuthors) {
  PlotRequest request = Comparison("curve.svg");
  request.xlabel = "episode (after 10 warm-up)";
  request.ylabel = "return (reward per episode)";
  request.legend = "outside";
  Plot(request);
  const std::string svg = Read(request.output);
  EXPECT_THAT(svg, HasSubstr("episode (after 10 warm-up)"));
  EXPECT_THAT(svg, HasSubstr("return (reward per episode)"));
  request.legend = "middle";
  request.overwrite = true;
  EXPECT_THAT(ErrorOf(request), HasSubstr("legend 'middle': use top-left"));
}

TEST_F(PlotOutputTest, MissingGnuplotSaysWhatToInstall) {
  PlotRequest request = Comparison("curve.svg");
  request.gnuplot = "rlbridge-no-such-gnuplot";
  EXPECT_THAT(ErrorOf(request), HasSubstr("gnuplot not found (rlbridge-no-such-gnuplot on PATH): install gnuplot-nox"));
  request.gnuplot = (folder_ / "absent/gnuplot").string();
  EXPECT_THAT(ErrorOf(request), HasSubstr("install gnuplot-nox"));
}

TEST_F(PlotOutputTest, GnuplotFailingIsReportedWithItsMessage) {
  // A "gnuplot" that fails as gnuplot does, message on stderr and exit status 1.
  const auto fake = Write("fake-gnuplot", "#!/bin/sh\necho 'line 3: unknown terminal type' >&2\nexit 1\n");
  std::filesystem::permissions(fake, std::filesystem::perms::owner_all);
  PlotRequest request = Comparison("curve.svg");
  request.gnuplot = fake.string();
  EXPECT_THAT(ErrorOf(request), HasSubstr("failed (exit 1): line 3: unknown terminal type"));
}

TEST_F(PlotOutputTest, AGnuplotThatHangsIsStoppedAtTheDeadline) {
  const auto fake = Write("hanging-gnuplot", "#!/bin/sh\nexec sleep 300\n");
  std::filesystem::permissions(fake, std::filesystem::perms::owner_all);
  try {
    RunGnuplot(fake.string(), "plot x\n", folder_, std::chrono::milliseconds(50));
    ADD_FAILURE() << "no PlotError";
  } catch (const PlotError& e) {
    EXPECT_THAT(e.what(), HasSubstr("did not finish within 0.05 s and was stopped"));
  }
}

TEST_F(PlotOutputTest, GnuplotEndingWithoutTheFileIsAnError) {
  PlotRequest request = Comparison("curve.svg");
  Write("curve.svg", "an old plot");  // not taken for the new one
  request.overwrite = true;
  request.gnuplot = "true";
  EXPECT_THAT(ErrorOf(request), HasSubstr("curve.svg: gnuplot ended without writing it"));
}

TEST_F(PlotOutputTest, AnUnknownExtensionOrNoOutputIsRefusedBeforeReadingAnything) {
  PlotRequest request;
  request.series = {{folder_ / "absent.csv", ""}};
  request.output = folder_ / "curve.jpg";
  EXPECT_THAT(ErrorOf(request), HasSubstr("unknown plot format '.jpg'"));
  request.output.clear();
  EXPECT_THAT(ErrorOf(request), HasSubstr("no output file"));
}

}  // namespace
}  // namespace rlbridge::plot
