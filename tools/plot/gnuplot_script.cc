#include "tools/plot/gnuplot_script.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <string_view>

#include "core/reporting/number_format.h"
#include "core/runs/aggregate.h"

namespace rlbridge::plot {
namespace {

// Okabe and Ito's colour-blind-safe palette ("Color Universal Design", 2002), its yellow (too pale
// on white) replaced by grey; one colour per series, so kMaxSeries is its size.
constexpr std::array<std::string_view, kMaxSeries> kColours{"#0072B2", "#D55E00", "#009E73", "#CC79A7",
                                                            "#E69F00", "#56B4E9", "#000000", "#808080"};
constexpr double kLineWidth = 2;
constexpr double kBandOutlineWidth = 0.6;  // thin, so overlapping bands stay apart without competing with the curves

// 16:10 throughout; the vector ones 5 in wide, a figure across a single-column page (LaTeX scales
// the .tex with \resizebox, the PDF with \includegraphics[width=...]).
constexpr std::string_view kSvgTerminal = "svg size 720,450 dynamic noenhanced font 'sans,12' background rgb 'white'";
constexpr std::string_view kPngTerminal = "pngcairo size 960,600 noenhanced font 'sans,16' background rgb 'white'";
constexpr std::string_view kPdfTerminal = "pdfcairo size 5in,3.125in noenhanced font 'sans,10'";
// The text goes to LaTeX (in the paper's own font), the drawing to a .pdf beside the .tex.
constexpr std::string_view kLatexTerminal = "cairolatex pdf input colortext size 5in,3.125in";

// A gnuplot single-quoted string: no escapes inside but '' for a quote; a line break would end
// the command, so it becomes a space.
std::string Quoted(std::string_view text) {
  std::string quoted = "'";
  for (char c : text) {
    if (c == '\'') quoted += "''";
    else if (c == '\n' || c == '\r') quoted += ' ';
    else quoted += c;
  }
  return quoted + "'";
}

// Text a reader sees: quoted for gnuplot, and for the LaTeX terminal also escaped for LaTeX.
std::string Text(std::string_view text, OutputFormat format) {
  return Quoted(format == OutputFormat::kLatex ? LatexEscape(std::string(text)) : std::string(text));
}

std::string_view TerminalOf(OutputFormat format) {
  switch (format) {
    case OutputFormat::kSvg: return kSvgTerminal;
    case OutputFormat::kPng: return kPngTerminal;
    case OutputFormat::kPdf: return kPdfTerminal;
    case OutputFormat::kLatex: return kLatexTerminal;
  }
  return kSvgTerminal;
}

// "mean episode_return ± 95 % CI": short enough to fit beside the axis.
std::string AxisLabel(const std::string& name, bool any_band) {
  return any_band ? "mean " + name + " ± 95 % CI" : name;
}

// Above the key, where it names what every curve shares: "trailing average of 10".
std::string SmoothingNote(const PlotRequest& request) {
  return std::string(request.smoothing_alignment == SmoothingAlignment::kCentred ? "centred" : "trailing") +
         " average of " + std::to_string(request.smoothing_window);
}

void AppendDatablock(std::string& script, const Curve& curve, std::size_t index) {
  script += "$curve" + std::to_string(index + 1) + " << EOD\n";
  for (std::size_t i = 0; i < curve.x.size(); ++i) {
    script += FormatShortest(curve.x[i]) + ' ' + FormatShortest(curve.y[i]);
    if (curve.has_band()) script += ' ' + FormatShortest(curve.half_width[i]);
    script += '\n';
  }
  script += "EOD\n";
}

// gnuplot's words for the key's place (plot.h's `legend`).
std::string KeyPlace(const PlotRequest& request, std::span<const Curve> curves) {
  if (request.legend == "auto") {
    int rising = 0;
    for (const Curve& c : curves) rising += c.y.back() >= c.y.front() ? 1 : -1;
    return rising >= 0 ? "bottom right" : "top right";
  }
  if (request.legend == "outside") return "outside right top";
  std::string place = request.legend;
  std::replace(place.begin(), place.end(), '-', ' ');
  return place;
}

}  // namespace

void CheckLegend(const std::string& legend) {
  for (std::string_view known : {"auto", "top-left", "top-right", "bottom-left", "bottom-right", "outside", "none"})
    if (legend == known) return;
  throw PlotError("legend '" + legend +
                  "': use top-left, top-right, bottom-left, bottom-right, outside, none or auto (where the curves are not)");
}

OutputFormat FormatOf(const std::filesystem::path& output) {
  std::string extension = output.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (extension == ".svg") return OutputFormat::kSvg;
  if (extension == ".png") return OutputFormat::kPng;
  if (extension == ".pdf") return OutputFormat::kPdf;
  if (extension == ".tex") return OutputFormat::kLatex;
  throw PlotError(output.string() + ": unknown plot format '" + extension +
                  "'; end the file name in .svg, .png, .pdf or .tex (LaTeX text with a .pdf drawing beside it)");
}

std::string GnuplotScript(const PlotRequest& request, std::span<const Curve> curves, OutputFormat format) {
  const bool any_band = std::any_of(curves.begin(), curves.end(), [](const Curve& c) { return c.has_band(); });
  std::string script = "# written by rlbridge plot\n";
  script += "set encoding utf8\n";
  script += "set terminal " + std::string(TerminalOf(format)) + "\n";
  script += "set output " + Quoted(request.output.filename().string()) + "\n";
  if (!request.title.empty()) script += "set title " + Text(request.title, format) + "\n";
  script += "set xlabel " + Text(request.xlabel.empty() ? request.x : request.xlabel, format) + "\n";
  script += "set ylabel " + Text(request.ylabel.empty() ? AxisLabel(request.y, any_band) : request.ylabel, format) + "\n";
  script += "set grid lc rgb '#d0d0d0'\n";
  // Whole numbers along x (episodes, steps) are printed as such: no 1e+06 beside 200000.
  const bool whole_x = std::all_of(curves.begin(), curves.end(), [](const Curve& c) {
    return std::all_of(c.x.begin(), c.x.end(), [](double x) { return x == std::floor(x) && std::abs(x) < 1e15; });
  });
  if (whole_x) script += "set format x '%.0f'\n";
  if (request.legend == "none") {
    script += "unset key\n";
  } else {
    script += "set key " + KeyPlace(request, curves) + " box lc rgb '#a0a0a0'";
    if (request.smoothing_window > 1) script += " title " + Text(SmoothingNote(request), format);
    script += "\n";
  }
  script += "set style fill transparent solid " + FormatShortest(request.band_alpha) + " noborder\n";
  for (std::size_t i = 0; i < curves.size(); ++i) AppendDatablock(script, curves[i], i);
  // Bands first, so that no band covers another series' curve.
  std::vector<std::string> elements;
  for (std::size_t i = 0; i < curves.size(); ++i) {
    if (!curves[i].has_band()) continue;
    elements.push_back("$curve" + std::to_string(i + 1) + " using 1:($2-$3):($2+$3) with filledcurves lc rgb '" +
                       std::string(kColours[i]) + "' notitle");
  }
  // Each band's edges in its colour (gnuplot 5.4's filledcurves draws no border), so where bands
  // overlap each one's extent still shows.
  for (std::size_t i = 0; i < curves.size(); ++i) {
    if (!curves[i].has_band()) continue;
    for (const char* edge : {"($2-$3)", "($2+$3)"})
      elements.push_back("$curve" + std::to_string(i + 1) + " using 1:" + edge + " with lines lw " +
                         FormatShortest(kBandOutlineWidth) + " lc rgb '" + std::string(kColours[i]) + "' notitle");
  }
  for (std::size_t i = 0; i < curves.size(); ++i) {
    elements.push_back("$curve" + std::to_string(i + 1) + " using 1:2 with lines lw " + FormatShortest(kLineWidth) +
                       " lc rgb '" + std::string(kColours[i]) + "' title " + Text(curves[i].label, format));
  }
  script += "plot ";
  for (std::size_t i = 0; i < elements.size(); ++i) script += (i == 0 ? "" : ", \\\n     ") + elements[i];
  script += "\n";
  return script;
}

}  // namespace rlbridge::plot
