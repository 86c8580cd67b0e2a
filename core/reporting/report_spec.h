// A report as the user writes it on the command line or in a config file: one CSV file, when to
// write a row, and the ordered columns. The grammar (also in `rlbridge run --help`):
//
//   spec     := item ("," item)*                  items in any order, each at most once
//   item     := "file=" PATH                      required; PATH may not contain ','
//             | "every=" trigger                  default: episode
//             | "columns=" column (";" column)*   default: episode;episode_length;episode_return
//   trigger  := "episode" | N "-episodes"         after every (N-th) episode end
//             | "step" | N "-steps"               after every (N-th) step, counted over the run
//             | "experiment"                      once, at the end of the run
//   column   := [source "."] value [":" accumulator]
//   source   := "experiment" (the default) | "agent" | "env" ("environment" is accepted too)
//   accumulator := "current" (the default: the value when the row is written)
//             | "mean" | "sum" | "min" | "max" | "count"  (over the samples since the last row)
//
// e.g. file=returns.csv,every=10-episodes,columns=episode;episode_return:mean;agent.td_error:max
// The column header is the column as written, in its shortest form: "episode",
// "episode_return:mean", "agent.td_error:max". Which values exist is known only once the agent
// and environment are chosen, so value names are checked when the report is bound (csv_report.h).
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "core/reporting/accumulator.h"
#include "core/reporting/report_trigger.h"

namespace rlbridge {

enum class ReportSource { kExperiment, kAgent, kEnvironment };
std::string_view ReportSourceName(ReportSource source);  // "experiment", "agent", "env"

struct ColumnSpec {
  ReportSource source = ReportSource::kExperiment;
  std::string value;
  Accumulator accumulator = Accumulator::kCurrent;

  std::string Header() const;
  bool operator==(const ColumnSpec&) const = default;
};

struct ReportSpec {
  std::string file;
  TriggerSpec trigger;
  std::vector<ColumnSpec> columns;

  // The spec string that parses back to this spec.
  std::string Spelling() const;
  bool operator==(const ReportSpec&) const = default;
};

// A spec the grammar rejects; what() names the offending item and lists what is valid.
class ReportSpecError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

ReportSpec ParseReportSpec(std::string_view text);
ColumnSpec ParseColumnSpec(std::string_view text);

// The report written when none is asked for: one row per episode with its number, length and
// return, into `file`.
ReportSpec DefaultReportSpec(std::string file = "episodes.csv");

}  // namespace rlbridge
