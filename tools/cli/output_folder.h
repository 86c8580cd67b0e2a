// Where `rlbridge run` and `rlbridge experiment` write their reports, so that no run loses an
// earlier one's data: by default a fresh folder per run, runs/<name>-<YYYYmmdd-HHMMSS>[-N]/ (N from
// 2 when that second already has one), or --out DIR; a report file that already exists is never
// replaced without --overwrite.
//
//   OutputFlags flags;  AddOutputFlags(command, flags);
//   OutputFolder folder = OutputFolder::Prepare(flags, "grid-q-learning", specs, runs);  // throws on a clash
//   ... build the reports; on bad input folder.DiscardIfUnused(); ...
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/reporting/report_spec.h"

namespace CLI {
class App;
}

namespace rlbridge::cli {

struct OutputFlags {
  std::string out;  // empty: a fresh folder under runs/
  bool overwrite = false;
};

void AddOutputFlags(CLI::App& command, OutputFlags& flags);

class OutputFolder {
 public:
  // Makes the folder and points every relative report file into it (absolute ones stay). Throws
  // std::invalid_argument naming the first file that exists (for `runs` > 1: its per-run files and
  // aggregates, run_files.h) and the flags that resolve it, unless --overwrite.
  static OutputFolder Prepare(const OutputFlags& flags, const std::string& default_name,
                              std::vector<ReportSpec>& specs, int runs);

  // Empty when no --out was given and every report file is absolute: nothing was made.
  const std::filesystem::path& path() const { return path_; }
  // "runs/grid-q-learning-20261215-200101/", or the report files when path() is empty.
  std::string Describe(const std::vector<ReportSpec>& specs) const;
  // Removes the folder again if this run made it and nothing was written into it (bad input found
  // after Prepare), so a mistyped parameter leaves no empty folders behind.
  void DiscardIfUnused() const;

 private:
  std::filesystem::path path_;
  bool created_ = false;
};

// "runs/grid-q-learning-20261215-200101": the default folder's name for this second, before any -N.
std::filesystem::path DefaultOutputPath(const std::string& default_name);

}  // namespace rlbridge::cli
