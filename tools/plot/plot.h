// Learning curves for papers: report or aggregate CSVs from `rlbridge run` drawn by gnuplot.
// Several series are several labelled curves (comparing agents); an aggregate (`--runs K`,
// core/runs/aggregate.h) is drawn as its mean with the 95 % confidence band filled beneath it.
// Smoothing is done here, in C++, so that it is exact and testable; gnuplot only draws.
//
//   Plot({.series = {{"q/episodes-aggregate.csv", "Q-learning"}, {"s/episodes-aggregate.csv", "SARSA"}},
//         .smoothing_window = 10, .output = "curve.svg"});
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace rlbridge::plot {

struct PlotSeries {
  std::filesystem::path csv;
  std::string label;  // empty: from the file name (with its folder when two file names coincide)
};

// How a smoothing window sits around the point it replaces (smoothing.h).
enum class SmoothingAlignment { kTrailing, kCentred };

struct PlotRequest {
  std::vector<PlotSeries> series;
  std::string x = "episode";
  std::string y = "episode_return";  // on an aggregate: its mean(y), with ci95(y) as the band
  // Binning, before smoothing: consecutive points in bins of `bin` each, a bin drawn as its mean x
  // and mean y (and mean band half-width); with max_points > 0, neighbouring bins merge in pairs
  // while there would be more than max_points (core/reporting/curve_bins.h, as `rlbridge ui`'s live
  // curve and Plot link do). bin 1 and max_points 0: every point as it is.
  std::int64_t bin = 1;
  std::size_t max_points = 0;
  int smoothing_window = 1;          // points per moving average; 1 = the data as it is
  SmoothingAlignment smoothing_alignment = SmoothingAlignment::kTrailing;
  // The format follows the extension: .svg, .png, .pdf, or .tex (gnuplot's cairolatex: the .tex
  // with the text, and the drawing beside it as a .pdf of the same name).
  std::filesystem::path output;
  std::string title;
  std::string xlabel;  // empty: the x column's name
  std::string ylabel;  // empty: the y column's name ("mean NAME ± 95 % CI" with bands)
  // Where the key goes: top-left, top-right, bottom-left, bottom-right, outside (right of the
  // plot) or none; auto: bottom-right when the curves end higher than they start (returns that
  // rise), else top-right, so the key sits where the curves are not.
  std::string legend = "auto";
  double band_alpha = 0.2;  // the 95 % bands' opacity, 0..1 (each band also has an outline)
  bool overwrite = false;   // replace an existing output (and a .tex's .pdf); else PlotError
  // Also keep the gnuplot script (its data inline) here, for an author to adjust and run again
  // with `gnuplot FILE` in the output's folder; empty: none.
  std::filesystem::path script;
  std::string gnuplot = "gnuplot";  // the program, looked up on PATH unless it has a '/'
};

class PlotError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The x or y column is not in a file (so `run --plot` can pass over reports of other values).
class MissingColumnError : public PlotError {
 public:
  using PlotError::PlotError;
};

// Writes request.output (an existing one, or a .tex's existing .pdf, only with `overwrite`; its
// folder must exist); the same request on the same files gives the same bytes. Throws PlotError with a message a user
// can act on: a missing or empty file, a missing column (naming the ones there), an unknown
// extension, an existing output without overwrite, a missing output folder, gnuplot missing or failing (with its own message). Safe to call from several threads
// at once (each call runs its own gnuplot on its own temporary script).
void Plot(const PlotRequest& request);

}  // namespace rlbridge::plot
