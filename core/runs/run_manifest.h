// The manifest of one sweep run, `manifest.json` in the run's folder: what ran (agent, environment,
// the fully resolved parameters, seed), with which rlbridge (version, commit), where (host), when
// (start, end, UTC) and how it ended (status, exit status, error, log). It is written LAST, into a
// temporary file renamed over the name, so a run killed at any point has either no manifest or a
// whole one: a sweep that restarts redoes exactly the runs without "status": "complete".
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/runs/sweep_plan.h"

namespace rlbridge {

inline constexpr const char* kManifestFile = "manifest.json";

// A change made while the run ran (`rlbridge ui`): a parameter, or the presentation toggle
// (experiment.presentation_steps), requested after `step` steps in episode `episode`; it applies
// between that step and the next.
struct RunChange {
  std::int64_t step = 0;
  std::int64_t episode = 0;
  std::string path;
  std::string value;
  std::string time;  // UTC, as start
};

struct RunManifest {
  std::string status;   // "complete", "failed" or "stopped"
  int exit_status = 0;  // 0 complete, 1 failed, 130/143 stopped by a signal
  std::string agent;
  std::string environment;
  std::string setting;
  SweepParameters parameters;
  int replicate = 0;
  std::uint64_t seed = 0;
  std::string version;
  std::string commit;
  std::string host;
  std::string start;  // "2026-12-17T10:22:38Z"
  std::string end;
  std::string error;  // empty when complete
  std::string log;    // the run's log file, relative to the run's folder
  std::string rerun;  // the `rlbridge run` command that repeats the run alone
  std::vector<RunChange> changes;  // written as "changes" only when there are any (a sweep has none)
};

// A word for a POSIX shell: as it is when it needs no quoting, else in single quotes.
std::string ShellWord(const std::string& word);

// Temp file + rename in `folder`; throws std::runtime_error naming the file when it cannot write.
void WriteManifest(const std::filesystem::path& folder, const RunManifest& manifest);

// std::nullopt when there is no manifest; throws std::runtime_error for one that does not parse.
std::optional<RunManifest> ReadManifest(const std::filesystem::path& folder);

// A manifest exists, parses and says "complete".
bool RunIsComplete(const std::filesystem::path& folder);

// Now, as "YYYY-mm-ddTHH:MM:SSZ".
std::string UtcTimestamp();

}  // namespace rlbridge
