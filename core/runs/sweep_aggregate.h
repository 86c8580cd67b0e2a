// `rlbridge aggregate DIR` for a sweep folder (sweep_runner.h): per setting, the aggregate CSV and
// LaTeX table of each report over that setting's complete runs (aggregate.h, the files `--runs`
// writes), and one summary across settings: each setting's score (a report column averaged over a
// run's rows, then mean/std/95 % CI over the runs) with the best setting per environment marked.
// The environment of a setting is the environment's name plus the setting's own env.* values, so
// `--sweep env.grid_type=a,b` compares agents' settings within each grid.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "core/runs/aggregate.h"

namespace rlbridge {

struct SweepAggregateOptions {
  std::string report;     // the report file the score comes from; empty: the sweep's first report
  std::string metric;     // its column; empty: episode_return if it has one, else its last column
  bool minimize = false;  // the best setting has the lowest score (a cost, steps to goal)
};

struct SettingScore {
  std::string environment;  // "grid" or "grid env.grid_type=simple"
  std::string setting;      // its folder name
  int planned = 0;          // runs in the sweep
  int complete = 0;         // runs aggregated
  Summary score;            // over the complete runs
  bool best = false;
};

struct UnfinishedRun {
  std::filesystem::path folder;  // inside the sweep folder
  std::string status;            // "failed", "stopped", "running" (started, not ended: still running, or
                                 // killed) or "missing" (no manifest: never started, or killed)
  std::string error;             // the manifest's error, if any
  std::filesystem::path log;     // its run.log when there is one (names the Slurm task's log there)
};

struct SweepAggregateResult {
  std::string report;
  std::string metric;
  std::vector<SettingScore> settings;     // in sweep order
  std::vector<UnfinishedRun> unfinished;  // in sweep order
  int pending = 0;                        // of them, runs not ended ("running" or "missing")
  std::vector<std::filesystem::path> files;
};

inline constexpr const char* kSummaryStem = "summary";

// Writes DIR/SETTING/NAME-aggregate.{csv,tex} per report and setting with complete runs and
// DIR/summary.{csv,tex}. Throws std::runtime_error / AggregateError naming the file and what is wrong
// (no sweep.json, an unknown report or metric, a report that does not parse).
SweepAggregateResult AggregateSweep(const std::filesystem::path& dir, const SweepAggregateOptions& options = {});

}  // namespace rlbridge
