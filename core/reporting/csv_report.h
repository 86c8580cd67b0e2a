// One report file: a CSV header row at the start, then one row each time the trigger fires, each
// row flushed as it is written so the file holds whole rows whenever the run stops (Ctrl-C
// included). It is an ExperimentObserver: the loop calls it on its own thread.
#pragma once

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
  // Binds every column to its value, throwing ReportSpecError that lists the valid values when a
  // name is unknown, then creates (truncates) `path`, throwing std::runtime_error if it cannot.
  // `sources` must outlive the report.
  CsvReport(const ReportSpec& spec, const ReportSources& sources, std::filesystem::path path);

  void ExperimentStarted() override;
  void StepDone() override;
  void EpisodeEnded() override;
  void ExperimentEnded() override;

  const std::filesystem::path& path() const { return path_; }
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
  void WriteLine(const std::string& line);

  std::filesystem::path path_;
  std::ofstream file_;
  ReportTrigger trigger_;
  std::string header_;
  std::vector<Column> columns_;
  std::int64_t rows_written_ = 0;
};

}  // namespace rlbridge
