#include "tools/plot/curves.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <system_error>

#include "core/reporting/curve_bins.h"
#include "core/runs/aggregate.h"
#include "tools/plot/smoothing.h"

namespace rlbridge::plot {
namespace {

constexpr std::string_view kMeanPrefix = "mean(";
constexpr std::string_view kBandPrefix = "ci95(";

std::optional<std::size_t> FindColumn(const CsvTable& table, const std::string& name) {
  const auto found = std::find(table.columns.begin(), table.columns.end(), name);
  if (found == table.columns.end()) return std::nullopt;
  return static_cast<std::size_t>(found - table.columns.begin());
}

// "c" for "mean(c)", nothing for any other name.
std::optional<std::string> MeanOf(const std::string& column) {
  if (!column.starts_with(kMeanPrefix) || !column.ends_with(')')) return std::nullopt;
  return column.substr(kMeanPrefix.size(), column.size() - kMeanPrefix.size() - 1);
}

bool IsAggregate(const CsvTable& table) {
  return std::any_of(table.columns.begin(), table.columns.end(), [](const auto& c) { return MeanOf(c).has_value(); });
}

// What a user can type for --x/--y: the report's own names (an aggregate's "c" of each "mean(c)").
std::string NamesToChooseFrom(const CsvTable& table) {
  std::string names;
  for (const auto& column : table.columns) {
    std::string name = column;
    if (IsAggregate(table)) {
      const auto mean_of = MeanOf(column);
      if (!mean_of) continue;
      name = *mean_of;
    }
    names += (names.empty() ? "" : ", ") + name;
  }
  return names;
}

struct ColumnChoice {
  std::size_t x = 0;
  std::size_t y = 0;
  std::optional<std::size_t> half_width;  // an aggregate's ci95 of y
};

std::size_t ResolveColumn(const CsvTable& table, const std::string& name, const char* axis,
                          const std::filesystem::path& csv) {
  if (auto index = FindColumn(table, name)) return *index;
  if (auto index = FindColumn(table, std::string(kMeanPrefix) + name + ")")) return *index;
  throw MissingColumnError(csv.string() + ": no column '" + name + "' for " + axis + "; its columns: " +
                  NamesToChooseFrom(table));
}

ColumnChoice ChooseColumns(const CsvTable& table, const PlotRequest& request, const std::filesystem::path& csv) {
  ColumnChoice choice;
  choice.x = ResolveColumn(table, request.x, "x", csv);
  choice.y = ResolveColumn(table, request.y, "y", csv);
  if (const auto mean_of = MeanOf(table.columns[choice.y]))
    choice.half_width = FindColumn(table, std::string(kBandPrefix) + *mean_of + ")");
  return choice;
}

CsvTable ReadTable(const std::filesystem::path& csv) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(csv, error))
    throw PlotError(csv.string() + ": no such file (give a report CSV written by `rlbridge run`)");
  if (const auto bytes = std::filesystem::file_size(csv, error); !error && bytes > kMaxCsvBytes)
    throw PlotError(csv.string() + ": " + std::to_string(bytes) + " bytes, more than the " +
                    std::to_string(kMaxCsvBytes) + " a plot reads; report fewer rows (--report every=N-episodes)");
  try {
    CsvTable table = ReadCsvTable(csv);
    if (table.rows.empty())
      throw PlotError(csv.string() + ": a header and no rows, nothing to plot (did the run finish an episode?)");
    return table;
  } catch (const AggregateError& e) {
    throw PlotError(e.what());
  }
}

// The curve's points in CurveBins' bins: each bin's mean x, mean y and mean half-width.
Curve Binned(Curve curve, const PlotRequest& request) {
  const std::size_t points = curve.x.size();
  const auto width = static_cast<std::size_t>(request.bin);
  const std::size_t fixed_bins = (points + width - 1) / width;
  const std::size_t max_bins = request.max_points > 0 ? std::min(request.max_points, fixed_bins) : fixed_bins;
  CurveBins bins(max_bins, request.bin);
  CurveBins half_widths(max_bins, request.bin);  // the same bins over the band, when there is one
  for (std::size_t i = 0; i < points; ++i) {
    bins.Add(curve.x[i], curve.y[i]);
    if (curve.has_band()) half_widths.Add(curve.x[i], curve.half_width[i]);
  }
  Curve binned;
  for (const CurveBin& bin : bins.bins()) {
    binned.x.push_back(bin.mean_x());
    binned.y.push_back(bin.mean_y());
  }
  for (const CurveBin& bin : half_widths.bins())
    if (curve.has_band()) binned.half_width.push_back(bin.mean_y());
  return binned;
}

Curve ReadCurve(const std::filesystem::path& csv, const PlotRequest& request) {
  const CsvTable table = ReadTable(csv);
  const ColumnChoice columns = ChooseColumns(table, request, csv);
  Curve curve;
  for (const auto& row : table.rows) {
    const auto x = row[columns.x], y = row[columns.y];
    if (!x || !y || !std::isfinite(*x) || !std::isfinite(*y)) continue;
    curve.x.push_back(*x);
    curve.y.push_back(*y);
    // A row only one run reached has no interval: the band closes onto the mean there.
    if (columns.half_width) {
      const auto half_width = row[*columns.half_width];
      curve.half_width.push_back(half_width && std::isfinite(*half_width) ? *half_width : 0.0);
    }
  }
  if (curve.x.empty())
    throw PlotError(csv.string() + ": no row has a number in both '" + table.columns[columns.x] + "' and '" +
                    table.columns[columns.y] + "'");
  if (request.bin > 1 || request.max_points > 0) curve = Binned(std::move(curve), request);
  curve.y = MovingAverage(curve.y, request.smoothing_window, request.smoothing_alignment);
  if (curve.has_band())
    curve.half_width = MovingAverage(curve.half_width, request.smoothing_window, request.smoothing_alignment);
  return curve;
}

// File stems, with the folder in front where two stems coincide (q/episodes vs sarsa/episodes).
std::vector<std::string> DefaultLabels(const std::vector<PlotSeries>& series) {
  std::vector<std::string> labels;
  for (const auto& s : series) labels.push_back(s.csv.stem().string());
  std::vector<std::string> qualified = labels;
  for (std::size_t i = 0; i < series.size(); ++i) {
    if (std::count(labels.begin(), labels.end(), labels[i]) > 1) {
      const auto folder = std::filesystem::absolute(series[i].csv).parent_path().filename();
      qualified[i] = (folder / series[i].csv.stem()).generic_string();
    }
  }
  return qualified;
}

}  // namespace

std::vector<Curve> LoadCurves(const PlotRequest& request) {
  if (request.series.empty()) throw PlotError("no CSV files to plot: give one or more report files");
  if (request.series.size() > kMaxSeries)
    throw PlotError(std::to_string(request.series.size()) + " CSV files: a plot draws at most " +
                    std::to_string(kMaxSeries) + " curves; make several plots");
  if (request.smoothing_window < 1 || request.smoothing_window > kMaxSmoothingWindow)
    throw PlotError("smoothing window " + std::to_string(request.smoothing_window) + ": must be from 1 (none) to " +
                    std::to_string(kMaxSmoothingWindow));
  if (!(request.band_alpha >= 0 && request.band_alpha <= 1))
    throw PlotError("band alpha " + std::to_string(request.band_alpha) + ": must be from 0 (clear) to 1 (solid)");
  if (request.bin < 1 || request.bin > kMaxBin)
    throw PlotError("bin " + std::to_string(request.bin) + ": must be from 1 (none) to " + std::to_string(kMaxBin) +
                    " points");
  if (request.max_points == 1 || request.max_points > kMaxPoints)
    throw PlotError("max points " + std::to_string(request.max_points) + ": must be 0 (no limit) or from 2 to " +
                    std::to_string(kMaxPoints));
  const std::vector<std::string> default_labels = DefaultLabels(request.series);
  std::vector<Curve> curves;
  for (std::size_t i = 0; i < request.series.size(); ++i) {
    Curve curve = ReadCurve(request.series[i].csv, request);
    curve.label = request.series[i].label.empty() ? default_labels[i] : request.series[i].label;
    curves.push_back(std::move(curve));
  }
  return curves;
}

}  // namespace rlbridge::plot
