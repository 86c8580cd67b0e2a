// `rlbridge plot`: learning curves from report or aggregate CSVs, one labelled curve per file, as
// an SVG, PNG, PDF or LaTeX figure. The drawing is tools/plot; this file only gathers the flags.
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "tools/cli/command.h"
#include "tools/cli/stderr_log.h"
#include "tools/plot/curves.h"
#include "tools/plot/plot.h"
#include "tools/plot/smoothing.h"

namespace rlbridge::cli {
namespace {

constexpr int kExitNotWritten = 1;

constexpr const char* kPlotFooter = R"(Files: reports of `rlbridge run` (episodes.csv) or the aggregates of `--runs K` (episodes-aggregate.csv),
  up to 8. An aggregate is drawn as its mean(Y) with the 95 % confidence band ci95(Y) around it; --x and --y
  name the report's columns either way (episode, episode_return). Rows without a number are left out.

Binning (--bin K, --max-points N), before smoothing: consecutive points in bins of K, each drawn as its
  mean (and its mean band); with --max-points, neighbouring bins merge in pairs (K doubles) until there are
  at most N, so a 1 M-episode run becomes a readable curve and a small file. `rlbridge ui`'s live curve
  and its Plot link bin the same way (--max-points 512).

Smoothing (--smooth W): each point becomes the mean of the W points of its window that exist (fewer at
  the ends): trailing (points i-W+1..i, the default) or centred (--smooth-align centred); the band is
  smoothed the same way.

Output (-o): the format follows the extension: .svg, .png, .pdf, or .tex for LaTeX (gnuplot's cairolatex:
  FILE.tex holds the text, set in the paper's font, and \includegraphics{FILE} the drawing FILE.pdf
  written beside it; \input{FILE.tex} in a document that loads graphicx and color). An existing file (or
  the .tex's .pdf) is never replaced without --overwrite; the output's folder must exist. The same CSVs
  give the same bytes.

Needs gnuplot (Debian gnuplot-nox). Exit codes: 0 written, 1 not written (the message says why).)";

struct PlotFlags {
  std::vector<std::string> files;
  std::vector<std::string> labels;
  std::string alignment = "trailing";
  plot::PlotRequest request;
};

int PlotFiles(const PlotFlags& flags) {
  try {
    if (flags.labels.size() > flags.files.size())
      throw plot::PlotError(std::to_string(flags.labels.size()) + " --label for " + std::to_string(flags.files.size()) +
                            " files: give at most one label per file, in the files' order");
    plot::PlotRequest request = flags.request;
    for (std::size_t i = 0; i < flags.files.size(); ++i)
      request.series.push_back({flags.files[i], i < flags.labels.size() ? flags.labels[i] : ""});
    request.smoothing_alignment =
        flags.alignment == "centred" ? plot::SmoothingAlignment::kCentred : plot::SmoothingAlignment::kTrailing;
    plot::Plot(request);
    StderrLog().info("rlbridge plot: wrote {}", request.output.string());
    return 0;
  } catch (const plot::PlotError& e) {
    std::cerr << "rlbridge plot: " << e.what() << "\n";
    return kExitNotWritten;
  }
}

void AddPlotCommand(CLI::App& root, int& exit_code) {
  auto flags = std::make_shared<PlotFlags>();
  CLI::App* command = root.add_subcommand("plot", "draw learning curves from report CSVs (gnuplot)");
  command->footer(kPlotFooter);
  command->add_option("files", flags->files, "report or aggregate CSV files, one curve each")->required();
  command->add_option("--label", flags->labels, "a curve's legend text, repeatable, in the files' order (default: file name)");
  command->add_option("--x", flags->request.x, "column along the x axis")->capture_default_str();
  command->add_option("--y", flags->request.y, "column along the y axis")->capture_default_str();
  command->add_option("--bin", flags->request.bin, "points per bin, each drawn as its mean (1 = none)")
      ->capture_default_str()
      ->check(CLI::Range(std::int64_t{1}, plot::kMaxBin));
  command->add_option("--max-points", flags->request.max_points, "at most this many bins, merging pairs (0 = no limit)")
      ->capture_default_str()
      ->check(CLI::Range(std::size_t{0}, plot::kMaxPoints));
  command->add_option("--smooth", flags->request.smoothing_window, "moving-average window in points (1 = none)")
      ->capture_default_str()
      ->check(CLI::Range(1, plot::kMaxSmoothingWindow));
  command->add_option("--smooth-align", flags->alignment, "where the window sits: trailing or centred")
      ->capture_default_str()
      ->check(CLI::IsMember({"trailing", "centred"}));
  command->add_option("--title", flags->request.title, "title above the plot (default: none, as papers caption it)");
  command->add_option("--xlabel", flags->request.xlabel, "x axis label, units and all (default: the --x column)");
  command->add_option("--ylabel", flags->request.ylabel, "y axis label (default: the --y column)");
  command->add_option("--legend", flags->request.legend,
                      "key place: top-left, top-right, bottom-left, bottom-right, outside, none, or auto (where the curves are not)")
      ->capture_default_str()
      ->check(CLI::IsMember({"auto", "top-left", "top-right", "bottom-left", "bottom-right", "outside", "none"}));
  command->add_option("--band-alpha", flags->request.band_alpha, "opacity of the 95 % bands, 0..1 (each is outlined too)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1.0));
  command->add_flag("--overwrite", flags->request.overwrite, "replace an existing output (and a .tex's .pdf)");
  command->add_option("--script", flags->request.script,
                      "also keep the gnuplot script (data inline) here, to adjust and rerun with gnuplot");
  command->add_option("-o,--output", flags->request.output, "the plot: FILE.svg, .png, .pdf or .tex")->required();
  command->callback([flags, &exit_code] { exit_code = PlotFiles(*flags); });
}

}  // namespace
}  // namespace rlbridge::cli

RLBRIDGE_COMMAND(rlbridge::cli::AddPlotCommand);
