#include "tools/plot/plot.h"

#include <fstream>
#include <system_error>
#include <vector>

#include "tools/plot/curves.h"
#include "tools/plot/gnuplot_process.h"
#include "tools/plot/gnuplot_script.h"

namespace rlbridge::plot {

void Plot(const PlotRequest& request) {
  if (request.output.empty() || !request.output.has_filename())
    throw PlotError("no output file: give one ending in .svg, .png, .pdf or .tex");
  const OutputFormat format = FormatOf(request.output);
  CheckLegend(request.legend);
  const std::vector<Curve> curves = LoadCurves(request);
  std::filesystem::path folder = request.output.parent_path();
  if (folder.empty()) folder = ".";
  std::error_code error;
  if (!std::filesystem::is_directory(folder, error))
    throw PlotError(folder.string() + ": no such folder for " + request.output.filename().string() + "; make it first");
  // cairolatex writes two files: the .tex and its drawing, the .pdf of the same name.
  std::vector<std::filesystem::path> outputs{request.output};
  if (format == OutputFormat::kLatex) outputs.push_back(std::filesystem::path(request.output).replace_extension(".pdf"));
  if (!request.overwrite)
    for (const auto& output : outputs)
      if (std::filesystem::exists(output, error))
        throw PlotError(output.string() + " exists; give --overwrite to replace it, or another -o");
  const std::string script = GnuplotScript(request, curves, format);
  if (!request.script.empty()) {
    std::ofstream file(request.script, std::ios::binary | std::ios::trunc);
    file << script;
    if (!file) throw PlotError(request.script.string() + ": cannot write the gnuplot script");
  }
  // Gone first (only reached with overwrite), so that a gnuplot that ends without writing cannot
  // leave the old plot looking new.
  for (const auto& output : outputs) std::filesystem::remove(output, error);
  RunGnuplot(request.gnuplot, script, folder);
  if (!std::filesystem::exists(request.output))
    throw PlotError(request.output.string() + ": gnuplot ended without writing it");
  if (format == OutputFormat::kPdf) FixPdfCreationDate(request.output);
  // cairolatex's drawing: the .tex's name with .pdf (its \includegraphics names it so).
  if (format == OutputFormat::kLatex) FixPdfCreationDate(std::filesystem::path(request.output).replace_extension(".pdf"));
}

}  // namespace rlbridge::plot
