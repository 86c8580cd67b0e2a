#include "core/reporting/csv_report.h"

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "core/reporting/number_format.h"

namespace rlbridge {
namespace {

const ReportedValues& SourceValues(const ReportSources& sources, ReportSource source) {
  switch (source) {
    case ReportSource::kAgent: return sources.agent;
    case ReportSource::kEnvironment: return sources.environment;
    case ReportSource::kExperiment: break;
  }
  return sources.experiment;
}

std::string SourceLabel(const ReportSources& sources, ReportSource source) {
  switch (source) {
    case ReportSource::kAgent: return "agent " + sources.agent_name;
    case ReportSource::kEnvironment: return "environment " + sources.environment_name;
    case ReportSource::kExperiment: break;
  }
  return "the experiment";
}

const ReportedValue& Bind(const ColumnSpec& column, const ReportSources& sources) {
  const ReportedValues& values = SourceValues(sources, column.source);
  if (const ReportedValue* value = values.Find(column.value)) return *value;
  std::string valid;
  for (const auto& v : values.All()) valid += (valid.empty() ? "" : ", ") + std::string(ReportSourceName(column.source)) + "." + v.name;
  throw ReportSpecError("column '" + column.Header() + "': " + SourceLabel(sources, column.source) +
                        " reports no value '" + column.value + "'; valid: " + (valid.empty() ? "none" : valid));
}

}  // namespace

CsvReport::CsvReport(const ReportSpec& spec, const ReportSources& sources, std::filesystem::path path)
    : path_(std::move(path)), trigger_(spec.trigger) {
  for (const ColumnSpec& column : spec.columns) {
    const ReportedValue& value = Bind(column, sources);
    columns_.push_back({&value, column.accumulator, value.cadence == ValueCadence::kEpisode, {}});
    header_ += (header_.empty() ? "" : ",") + column.Header();
  }
  file_.open(path_, std::ios::out | std::ios::trunc | std::ios::binary);
  if (!file_) throw std::runtime_error("report " + path_.string() + ": cannot create file: " + std::strerror(errno));
}

void CsvReport::ExperimentStarted() {
  for (Column& column : columns_) column.window.Reset();
  WriteLine(header_);
}

void CsvReport::StepDone() {
  SampleColumns(false);
  if (trigger_.StepDone()) WriteRow();
}

void CsvReport::EpisodeEnded() {
  SampleColumns(true);
  if (trigger_.EpisodeEnded()) WriteRow();
}

void CsvReport::ExperimentEnded() {
  if (!file_.is_open()) return;  // already ended
  if (trigger_.ExperimentEnded()) WriteRow();
  file_.close();
}

void CsvReport::SampleColumns(bool at_episode_end) {
  for (Column& column : columns_)
    if (column.accumulator != Accumulator::kCurrent && column.sampled_at_episode_end == at_episode_end)
      column.window.Add(column.value->read());
}

void CsvReport::WriteRow() {
  std::string line;
  for (std::size_t i = 0; i < columns_.size(); ++i) {
    Column& column = columns_[i];
    const auto cell = column.accumulator == Accumulator::kCurrent ? column.value->read()
                                                                  : column.window.Statistic(column.accumulator);
    line += (i ? "," : "") + FormatCell(cell);
    column.window.Reset();
  }
  WriteLine(line);
  trigger_.RowWritten();
  ++rows_written_;
}

void CsvReport::WriteLine(const std::string& line) {
  // One write and a flush per line: a reader (or a run stopped by a signal) sees whole rows only.
  file_ << line << '\n';
  file_.flush();
  if (!file_) throw std::runtime_error("report " + path_.string() + ": write failed: " + std::strerror(errno));
}

}  // namespace rlbridge
