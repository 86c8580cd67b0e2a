// The points of each curve, read from a report or aggregate CSV and smoothed: what the gnuplot
// script draws, and what tests check without drawing anything.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "tools/plot/plot.h"

namespace rlbridge::plot {

// Bounds on what is read from outside: beyond these a plot is unreadable anyway.
inline constexpr std::size_t kMaxSeries = 8;                          // one colour each (gnuplot_script.cc)
inline constexpr std::int64_t kMaxBin = 1'000'000'000;                // points per bin (--bin)
inline constexpr std::size_t kMaxPoints = 1'000'000;                    // --max-points
inline constexpr std::uintmax_t kMaxCsvBytes = std::uintmax_t{64} << 20;  // ~4 M rows of a 3-column report

struct Curve {
  std::string label;
  std::vector<double> x;
  std::vector<double> y;
  // The 95 % confidence half-width at each point (an aggregate's ci95 column, smoothed like y);
  // empty for a single run's report, which has no band.
  std::vector<double> half_width;
  bool has_band() const { return !half_width.empty(); }
};

// One curve per series, in order, labelled (plot.h), with points whose x or y cell is empty or not
// finite left out; throws PlotError naming the file and what to change.
std::vector<Curve> LoadCurves(const PlotRequest& request);

}  // namespace rlbridge::plot
