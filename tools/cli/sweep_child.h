// Each run of `rlbridge sweep` and `rlbridge sweep-task` in a child process of its own
// (`rlbridge sweep-task DIR --run I`), so that a run that hits a fatal signal (a crash in a
// component, an abort) ends only itself: its manifest says "failed" with the signal, its output is in
// its run.log, and the sweep goes on with the other runs. The cost is one exec per run
// (tests/bench/sweep_bench measures it), small against any run worth sweeping.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "core/runs/sweep_runner.h"

namespace rlbridge::cli {

// A SweepRunner that runs sweep.runs[index] as `program sweep-task DIR --run INDEX --plugin ...`
// with its stdout and stderr appended to the run's run.log, forwards a stop signal this process
// receives, and returns the manifest the child wrote, or a failed one naming how the child died.
SweepRunner ChildProcessRunner(const SweepFile& sweep, const std::filesystem::path& dir,
                               const SweepIdentity& identity, std::vector<std::string> plugins);

}  // namespace rlbridge::cli
