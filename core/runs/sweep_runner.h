// A sweep folder and the runs in it: `sweep.json` (the plan: agent, environment, base parameters,
// reports and every run with its folder, resolved parameters and seed) and one folder per run with
// its report files, `run.log` and, last, `manifest.json` (run_manifest.h). The local runner and
// each Slurm array task call RunSweepRuns on their share of the runs; runs already complete are
// skipped, so running a sweep again finishes only what a kill, a failure or a stop left undone.
// Runs execute on threads (RunSeries with one run each), in this process or, with a SweepRunner that
// starts one (tools/cli/sweep_child.h), each in a child process of its own.
#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "core/config/run_settings.h"
#include "core/runs/run_manifest.h"
#include "core/runs/sweep_plan.h"

namespace rlbridge {

inline constexpr const char* kSweepFile = "sweep.json";
inline constexpr const char* kRunLogFile = "run.log";

struct SweepFile {
  RunSettings base;  // agent, environment, base parameters, report specs
  std::vector<SweepRun> runs;
};

// The file's text (stable: the same plan always gives the same bytes, so a rerun can compare).
std::string SweepFileText(const SweepFile& sweep);
// Writes `dir`/sweep.json atomically (temp + rename).
void WriteSweepFile(const std::filesystem::path& dir, const SweepFile& sweep);
// Throws std::runtime_error naming the file when it is missing or malformed.
SweepFile ReadSweepFile(const std::filesystem::path& dir);

// What the manifests say about the program that ran them.
struct SweepIdentity {
  std::string version;
  std::string commit;
  std::string host;
};

struct SweepBatch {
  std::vector<std::size_t> completed;  // indices into sweep.runs that ran to the end now
  std::vector<std::size_t> skipped;    // complete before
  std::vector<std::size_t> failed;     // ran and failed (manifest status "failed")
  bool stopped = false;                // a stop request cut a run or kept one from starting
};

// Called on the run's thread when a run has finished and its manifest is written.
using RunFinished = std::function<void(std::size_t index, const RunManifest& manifest)>;

// Runs one run here, in this process: removes whatever an earlier attempt left in its folder but
// run.log, writes a "running" manifest, runs it and writes its final manifest ("complete", "failed"
// with the exception's message, or "stopped"). `stop_requested` is polled between steps.
RunManifest RunSweepRun(const SweepFile& sweep, std::size_t index, const std::filesystem::path& dir,
                        const SweepIdentity& identity, const std::function<bool()>& stop_requested = {});

// For a run whose process died before its manifest said how it ended (a fatal signal, or a stop
// signal sent twice): its manifest with `status` ("failed" or "stopped") and `error`, and the line
// in its run.log.
RunManifest RecordRunEnd(const SweepFile& sweep, std::size_t index, const std::filesystem::path& dir,
                         const SweepIdentity& identity, const std::string& status, const std::string& error);

// How RunSweepRuns runs one run: RunSweepRun by default; a launcher may run it in a child process
// instead, so that a run that crashes ends only itself.
using SweepRunner = std::function<RunManifest(std::size_t index)>;

// Runs sweep.runs[i] for each i in `indices` that is not complete, `jobs` at a time, each with
// `runner` (RunSweepRun here when empty). `stop_requested` is polled before each run starts and, by
// RunSweepRun, between steps (thread-safe); a stopped run gets a "stopped" manifest, a run not
// started gets none.
SweepBatch RunSweepRuns(const SweepFile& sweep, const std::filesystem::path& dir, std::span<const std::size_t> indices,
                        int jobs, const SweepIdentity& identity, const std::function<bool()>& stop_requested = {},
                        const RunFinished& finished = {}, const SweepRunner& runner = {});

// Builds each setting's experiment once (no run, no file), so an unknown component or a bad
// parameter value throws (the core's message, prefixed with the setting) before any run starts.
void CheckSweepSettings(const SweepFile& sweep);

// The indices of the runs whose manifest does not say complete.
std::vector<std::size_t> IncompleteRuns(const SweepFile& sweep, const std::filesystem::path& dir);

}  // namespace rlbridge
