// `rlbridge aggregate DIR`: a sweep folder's per-setting aggregates and its summary across settings
// (core/runs/sweep_aggregate.h), and the runs that did not complete, each with its log.
#include <CLI/CLI.hpp>
#include <iostream>
#include <string>

#include "core/reporting/number_format.h"
#include "core/runs/run_files.h"
#include "core/runs/sweep_aggregate.h"
#include "tools/cli/command.h"
#include "tools/cli/stderr_log.h"
#include "tools/plot/plot.h"

namespace rlbridge::cli {
namespace {

constexpr int kExitUnfinished = 1;

struct AggregateFlags {
  std::string dir;
  SweepAggregateOptions options;
  std::string plot;  // empty: no plot
};

constexpr std::size_t kMaxPlottedSettings = 8;  // tools/plot draws at most 8 curves

// --plot FILE: the scored report's aggregate of every setting with complete runs, one curve each.
int PlotSettings(const SweepAggregateResult& result, const AggregateFlags& flags) {
  plot::PlotRequest request;
  request.y = result.metric;
  request.output = flags.plot;
  request.overwrite = true;  // derived, like the tables the aggregate writes again each time
  for (const SettingScore& s : result.settings)
    if (s.complete > 0)
      request.series.push_back(
          {AggregatePath(std::filesystem::path(flags.dir) / s.setting / result.report, ".csv"), s.setting});
  if (request.series.size() > kMaxPlottedSettings) {
    std::cerr << "rlbridge aggregate: --plot: " << request.series.size() << " settings, at most " << kMaxPlottedSettings
              << " curves fit one plot; pick settings with `rlbridge plot DIR/SETTING/"
              << AggregatePath(result.report, ".csv").string() << " ...`\n";
    return kExitBadInput;
  }
  try {
    plot::Plot(request);
  } catch (const plot::PlotError& e) {
    std::cerr << "rlbridge aggregate: --plot: " << e.what() << "\n";
    return kExitBadInput;
  }
  StderrLog().info("rlbridge aggregate: plotted the settings side by side in {}", flags.plot);
  return 0;
}

int AggregateFolder(const AggregateFlags& flags) {
  SweepAggregateResult result;
  try {
    result = AggregateSweep(flags.dir, flags.options);
  } catch (const std::exception& e) {
    std::cerr << "rlbridge aggregate: " << e.what() << "\n";
    return kExitBadInput;
  }
  // stdout: the summary, one setting a line, the best per environment starred.
  std::cout << "score: mean of " << result.metric << " over each run's rows of " << result.report << "\n";
  for (const SettingScore& s : result.settings)
    std::cout << (s.best ? "* " : "  ") << s.environment << "  " << s.setting << "  " << s.complete << "/" << s.planned
              << " runs  " << FormatCell(s.score.mean) << " +- " << FormatCell(s.score.confidence_half_width) << "\n";
  for (const UnfinishedRun& run : result.unfinished)
    std::cerr << "rlbridge aggregate: " << run.folder.string() << " " << run.status
              << (run.error.empty() ? "" : ": " + run.error)
              << (run.log.empty() ? "; no log (never started)" : "; log " + run.log.string()) << "\n";
  std::size_t planned = 0;
  for (const SettingScore& s : result.settings) planned += static_cast<std::size_t>(s.planned);
  if (result.pending > 0)
    std::cerr << "rlbridge aggregate: " << result.pending << " of " << planned
              << " runs pending (started and not ended, or never started); aggregated the "
              << planned - result.unfinished.size() << " complete\n";
  StderrLog().info("rlbridge aggregate: wrote {} files; {} runs not complete", result.files.size(),
                   result.unfinished.size());
  if (!flags.plot.empty())
    if (const int plot_exit = PlotSettings(result, flags); plot_exit != 0) return plot_exit;
  return result.unfinished.empty() ? 0 : kExitUnfinished;
}

void AddAggregateCommand(CLI::App& root, int& exit_code) {
  auto flags = std::make_shared<AggregateFlags>();
  CLI::App* command =
      root.add_subcommand("aggregate", "per-setting aggregates and a summary across settings of a sweep folder");
  command->footer(
      "Writes DIR/SETTING/NAME-aggregate.{csv,tex} (as `rlbridge run --runs`) and DIR/summary.{csv,tex}: per setting "
      "the\n"
      "mean, std and 95 % CI over runs of the --metric column averaged over each run's rows, best per environment "
      "marked.\n"
      "Runs that failed, stopped or never finished are listed on stderr with their run.log. Exit codes: 0 all "
      "complete,\n"
      "1 some runs not complete (tables still written), 2 bad input.");
  command->add_option("dir", flags->dir, "the sweep folder (holding sweep.json)")->required();
  command->add_option("--report", flags->options.report, "report file to score (default: the sweep's first)");
  command->add_option("--metric", flags->options.metric, "column to score (default: episode_return, else the last)");
  command->add_flag("--minimize", flags->options.minimize, "the best setting has the lowest score");
  command->add_option("--plot", flags->plot,
                      "also draw each setting's aggregate curve of the metric side by side (FILE.svg/.png/.pdf/.tex)");
  command->callback([flags, &exit_code] { exit_code = AggregateFolder(*flags); });
}

}  // namespace
}  // namespace rlbridge::cli

RLBRIDGE_COMMAND(rlbridge::cli::AddAggregateCommand);
