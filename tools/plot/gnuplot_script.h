// The gnuplot script that draws the curves: the terminal for the output's format, the labels, and
// each curve's points inline as a datablock ($curveN), so the script alone is the whole plot and
// no data file is left behind.
//   datablock columns: x, y (smoothed), and for an aggregate the smoothed 95 % half-width
//   drawn: the band as filledcurves between y - half-width and y + half-width, the curve on top
#pragma once

#include <filesystem>
#include <span>
#include <string>

#include "tools/plot/curves.h"
#include "tools/plot/plot.h"

namespace rlbridge::plot {

enum class OutputFormat { kSvg, kPng, kPdf, kLatex };

// PlotError naming the choices for a legend place plot.h does not know.
void CheckLegend(const std::string& legend);

// From the extension (case-insensitive); PlotError naming the ones there are for any other.
OutputFormat FormatOf(const std::filesystem::path& output);

// gnuplot runs in the output's folder, so the script names the output by its file name alone
// (cairolatex writes that name into the .tex's \includegraphics, which must not be a path).
std::string GnuplotScript(const PlotRequest& request, std::span<const Curve> curves, OutputFormat format);

}  // namespace rlbridge::plot
