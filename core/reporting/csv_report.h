// One report file: a CSV header row at the start, then one row each time the trigger fires. Rows
// collect in a buffer that goes to the file as whole rows once a second has passed since the last
// write (looked at on each row and every kStepsBetweenClockReads steps), at ExperimentEnded and
// when the report is destroyed: a run stopped by SIGINT or SIGTERM (which end the experiment) or
// by an error keeps every row, a killed one (SIGKILL, a crash) all but about the last second's, and
// a run with short episodes does not pay a write and a flush per row. It is an
// ExperimentObserver: the loop calls it on its own thread.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "core/experiment_observer.h"
#include "core/reported_values.h"
#include "core/reporting/accumulator.h"
#include "core/reporting/report_spec.h"

namespace rlbridge {

// Where columns read their values, and the names the error messages use for the sources.
struct ReportSources {
  const ReportedValues& experiment;
  const ReportedValues& agent;
  const ReportedValues& environment;
  std::string agent_name = "the agent";
  std::string environment_name = "the environment";
};

class CsvReport final : public ExperimentObserver {
 public:
  using Clock = std::chrono::steady_clock;
  // How old the oldest buffered row may get before it is written out.
  static constexpr Clock::duration kFlushInterval = std::chrono::seconds(1);
  // Reading the clock costs about as much as a grid step, so a step reads it only this often.
  static constexpr int kStepsBetweenClockReads = 64;
  // Rows are written early once this many bytes wait, so a fast run's buffer never outgrows the
  // capacity reserved at construction (no allocation per row) and memory stays bounded.
  static constexpr std::size_t kBufferBytes = 64 * 1024;

  // Binds every column to its value, throwing ReportSpecError that lists the valid values when a
  // name is unknown, then creates (truncates) `path`, throwing std::runtime_error if it cannot.
  // `sources` must outlive the report.
  // `now` is the clock (a test's own).
  CsvReport(const ReportSpec& spec, const ReportSources& sources, std::filesystem::path path,
            Clock::time_point (*now)() = &Clock::now);
  // Writes what is still buffered (an experiment that ended by an exception); errors are dropped.
  ~CsvReport() override;
  CsvReport(const CsvReport&) = delete;
  CsvReport& operator=(const CsvReport&) = delete;

  void ExperimentStarted() override;
  void StepDone() override;
  void EpisodeEnded() override;
  void ExperimentEnded() override;

  const std::filesystem::path& path() const { return path_; }
  // Rows made so far, buffered or on disk.
  std::int64_t rows_written() const { return rows_written_; }

 private:
  struct Column {
    const ReportedValue* value;
    Accumulator accumulator;
    // A per-episode value is sampled when the episode ends, so `episode_return:mean` over
    // every=10-episodes is the mean of ten returns; a per-step value after every step.
    bool sampled_at_episode_end;
    SampleWindow window;
  };

  void SampleColumns(bool at_episode_end);
  void WriteRow();
  void FlushIfDue();
  void Flush();

  std::filesystem::path path_;
  std::ofstream file_;
  ReportTrigger trigger_;
  std::string header_;
  std::vector<Column> columns_;
  std::int64_t rows_written_ = 0;
  std::string pending_;  // whole rows, each ending in '\n', not yet in the file
  Clock::time_point (*now_)();
  Clock::time_point last_flush_{};
  int steps_until_clock_read_ = kStepsBetweenClockReads;
};

}  // namespace rlbridge
