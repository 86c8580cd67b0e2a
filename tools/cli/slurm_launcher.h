// `rlbridge sweep --launcher slurm`: a job array whose task i runs runs [i*chunk, (i+1)*chunk) of the
// sweep with `rlbridge sweep-task`, and an aggregate job that starts after the array whatever its
// tasks' fate (--dependency=afterany), both submitted with sbatch. Only tasks holding an incomplete
// run are in the array, so submitting the same sweep again reruns just what failed or never ran.
// Scripts and logs live in DIR/slurm/; DIR and the rlbridge binary must be on a file system every
// node sees.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace rlbridge::cli {

struct SlurmOptions {
  std::string partition;                 // empty: the cluster's default
  std::string time;                      // --time per task, e.g. 01:00:00; empty: the partition's
  int cpus_per_task = 1;                 // also the threads a task runs its runs on
  int chunk = 1;                         // runs per array task
  std::vector<std::string> sbatch_args;  // passed as #SBATCH lines (--mem=4G, --account=x)
  bool dry_run = false;                  // write and print the scripts, submit nothing
  std::vector<std::string> plugins;      // --plugin files (absolute) each task loads
  std::string plugin_path;               // RLBRIDGE_PLUGIN_PATH set for each task; empty: none set
};

struct SlurmScripts {
  std::filesystem::path array_script;      // DIR/slurm/array.sh
  std::filesystem::path aggregate_script;  // DIR/slurm/aggregate.sh
  std::string array_spec;                  // "0-3,7": the tasks to run; empty: nothing left to run
};

// "0-3,7" for {0,1,2,3,7} (sorted, distinct).
std::string ArraySpec(const std::vector<std::size_t>& tasks);

// Writes the two scripts for the runs in `incomplete` (indices into the sweep's runs). `program` is
// the rlbridge binary the tasks run. Throws std::invalid_argument for a bad chunk or cpu count.
SlurmScripts WriteSlurmScripts(const std::filesystem::path& dir, const std::filesystem::path& program,
                               std::size_t total_runs, const std::vector<std::size_t>& incomplete,
                               const SlurmOptions& options);

struct SlurmSubmission {
  std::string array_job;  // empty when no task was left to run
  std::string aggregate_job;
};

// DIR/slurm/jobs: the job ids of the last submission, one a line, for the next one to check.
inline constexpr const char* kSubmittedJobsFile = "jobs";

// sbatch --parsable for the array (if any task) and the aggregate job after it; their ids go to
// DIR/slurm/jobs. Throws std::runtime_error with sbatch's output when sbatch cannot be started or
// refuses a script.
SlurmSubmission SubmitSlurmScripts(const SlurmScripts& scripts);

// The jobs of DIR's last submission that squeue still lists (pending or running; an array's tasks
// as squeue prints them, "123_[2-5]", "123_1"); empty when none is or nothing was submitted. A
// resubmission while any is listed would run a run twice. Throws std::runtime_error when squeue
// cannot answer.
std::vector<std::string> StillQueuedJobs(const std::filesystem::path& dir);

}  // namespace rlbridge::cli
