#include "tools/cli/output_folder.h"

#include <algorithm>
#include <ctime>
#include <stdexcept>
#include <system_error>

#include <CLI/CLI.hpp>

#include "core/runs/run_files.h"

namespace rlbridge::cli {
namespace {

namespace fs = std::filesystem;

// The files one report spec leaves: the file itself, or each run's file and the two aggregates.
std::vector<fs::path> FilesOf(const ReportSpec& spec, int runs) {
  if (runs <= 1) return {spec.file};
  std::vector<fs::path> files;
  for (int run = 1; run <= runs; ++run) files.push_back(PerRunPath(spec.file, run));
  files.push_back(AggregatePath(spec.file, ".csv"));
  files.push_back(AggregatePath(spec.file, ".tex"));
  return files;
}

}  // namespace

void AddOutputFlags(CLI::App& command, OutputFlags& flags) {
  command.add_option("--out", flags.out,
                     "folder for the reports (relative report files go inside it); default: a fresh "
                     "runs/NAME-YYYYmmdd-HHMMSS/ per run");
  command.add_flag("--overwrite", flags.overwrite, "replace report files that already exist (never done without it)");
}

fs::path DefaultOutputPath(const std::string& default_name) {
  const std::time_t now = std::time(nullptr);
  std::tm local{};
  localtime_r(&now, &local);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", &local);
  return fs::path("runs") / (default_name + "-" + stamp);
}

OutputFolder OutputFolder::Prepare(const OutputFlags& flags, const std::string& default_name,
                                   std::vector<ReportSpec>& specs, int runs) {
  OutputFolder folder;
  std::error_code error;
  if (!flags.out.empty()) {
    folder.path_ = flags.out;
    folder.created_ = fs::create_directories(folder.path_, error);
    if (error) throw std::invalid_argument("--out " + flags.out + ": cannot make the folder: " + error.message());
  } else if (std::all_of(specs.begin(), specs.end(),
                         [](const ReportSpec& spec) { return fs::path(spec.file).is_absolute(); })) {
    // Every report already names where it goes: no folder to make (path() stays empty).
  } else {
    const fs::path base = DefaultOutputPath(default_name);
    fs::create_directories(base.parent_path(), error);
    if (error)
      throw std::invalid_argument("cannot make " + base.parent_path().string() + "/ for the reports: " +
                                  error.message() + "; choose a folder with --out DIR");
    // create_directory is the test and the claim in one step, so two runs started in the same
    // second get two folders.
    for (int n = 1;; ++n) {
      folder.path_ = n == 1 ? base : fs::path(base.string() + "-" + std::to_string(n));
      if (fs::create_directory(folder.path_, error)) break;
      if (error)
        throw std::invalid_argument("cannot make " + folder.path_.string() + " for the reports: " + error.message() +
                                    "; choose a folder with --out DIR");
    }
    folder.created_ = true;
  }
  for (ReportSpec& spec : specs)
    if (fs::path(spec.file).is_relative()) spec.file = (folder.path_ / spec.file).lexically_normal().string();
  if (flags.overwrite) return folder;
  for (const ReportSpec& spec : specs) {
    for (const fs::path& file : FilesOf(spec, runs)) {
      if (!fs::exists(file)) continue;
      folder.DiscardIfUnused();
      throw std::invalid_argument(file.string() + " already exists (an earlier run's report); it is kept: choose "
                                  "another folder with --out DIR, or pass --overwrite to replace it");
    }
  }
  return folder;
}

std::string OutputFolder::Describe(const std::vector<ReportSpec>& specs) const {
  if (!path_.empty()) return path_.string() + "/";
  std::string files;
  for (const ReportSpec& spec : specs) files += (files.empty() ? "" : ", ") + spec.file;
  return files;
}

void OutputFolder::DiscardIfUnused() const {
  std::error_code ignored;
  if (created_ && fs::is_empty(path_, ignored)) fs::remove(path_, ignored);
}

}  // namespace rlbridge::cli
