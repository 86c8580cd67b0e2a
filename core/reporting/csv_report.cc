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

CsvReport::CsvReport(const ReportSpec& spec, const ReportSources& sources, std::filesystem::path path,
                     Clock::time_point (*now)())
    : path_(std::move(path)), trigger_(spec.trigger), now_(now) {
  for (const ColumnSpec& column : spec.columns) {
    const ReportedValue& value = Bind(column, sources);
    columns_.push_back({&value, column.accumulator, value.cadence == ValueCadence::kEpisode, {}});
    header_ += (header_.empty() ? "" : ",") + column.Header();
  }
  pending_.reserve(2 * kBufferBytes);  // a row may start just below kBufferBytes
  file_.open(path_, std::ios::out | std::ios::trunc | std::ios::binary);
  if (!file_) throw std::runtime_error("report " + path_.string() + ": cannot create file: " + std::strerror(errno));
}

CsvReport::~CsvReport() {
  try {
    if (file_.is_open()) Flush();
  } catch (const std::exception&) {  // a destructor cannot report it; ExperimentEnded would have
  }
}

void CsvReport::ExperimentStarted() {
  for (Column& column : columns_) column.window.Reset();
  pending_ += header_;
  pending_ += '\n';
  Flush();  // the header at once, so a reader sees the columns before the first second is over
}

void CsvReport::StepDone() {
  SampleColumns(false);
  if (trigger_.StepDone()) WriteRow();
  if (--steps_until_clock_read_ == 0) {
    steps_until_clock_read_ = kStepsBetweenClockReads;
    if (!pending_.empty()) FlushIfDue();
  }
}

void CsvReport::EpisodeEnded() {
  SampleColumns(true);
  if (trigger_.EpisodeEnded()) WriteRow();
}

void CsvReport::ExperimentEnded() {
  if (!file_.is_open()) return;  // already ended
  if (trigger_.ExperimentEnded()) WriteRow();
  Flush();
  file_.close();
}

void CsvReport::SampleColumns(bool at_episode_end) {
  for (Column& column : columns_)
    if (column.accumulator != Accumulator::kCurrent && column.sampled_at_episode_end == at_episode_end)
      column.window.Add(column.value->read());
}

void CsvReport::WriteRow() {
  for (std::size_t i = 0; i < columns_.size(); ++i) {
    Column& column = columns_[i];
    const auto cell = column.accumulator == Accumulator::kCurrent ? column.value->read()
                                                                  : column.window.Statistic(column.accumulator);
    if (i) pending_ += ',';
    AppendCell(pending_, cell);
    column.window.Reset();
  }
  pending_ += '\n';
  trigger_.RowWritten();
  ++rows_written_;
  if (pending_.size() >= kBufferBytes) Flush();
  else FlushIfDue();
}

void CsvReport::FlushIfDue() {
  if (now_() - last_flush_ >= kFlushInterval) Flush();
}

void CsvReport::Flush() {
  // The buffer holds whole rows only, written with one write and a flush: a reader (or a run
  // killed between two flushes) sees whole rows only.
  last_flush_ = now_();
  if (pending_.empty()) return;
  file_.write(pending_.data(), static_cast<std::streamsize>(pending_.size()));
  file_.flush();
  pending_.clear();  // keeps its capacity: no allocation per row once the buffer has grown
  if (!file_) throw std::runtime_error("report " + path_.string() + ": write failed: " + std::strerror(errno));
}

}  // namespace rlbridge
