#include "tools/cli/slurm_launcher.h"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

extern char** environ;

namespace rlbridge::cli {
namespace {

namespace fs = std::filesystem;

// Single quotes for the shell: the script must survive folders with spaces.
std::string ShellQuoted(const std::string& word) {
  std::string quoted = "'";
  for (char c : word) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

void WriteScript(const fs::path& path, const std::string& text) {
  {
    std::ofstream file(path, std::ios::binary | std::ios::trunc);
    file << text;
    if (!file.flush()) throw std::runtime_error(path.string() + ": cannot write the Slurm script");
  }
  fs::permissions(path, fs::perms::owner_exec | fs::perms::group_exec, fs::perm_options::add);
}

std::string Header(const std::string& job_name, const std::string& output, const SlurmOptions& options) {
  std::string text = "#!/bin/bash\n#SBATCH --job-name=" + job_name + "\n#SBATCH --output=" + output + "\n";
  if (!options.partition.empty()) text += "#SBATCH --partition=" + options.partition + "\n";
  if (!options.time.empty()) text += "#SBATCH --time=" + options.time + "\n";
  for (const std::string& arg : options.sbatch_args) text += "#SBATCH " + arg + "\n";
  return text;
}

// Runs argv, returns (exit status, stdout + stderr).
std::pair<int, std::string> Capture(const std::vector<std::string>& argv) {
  int pipe_fds[2];
  if (pipe(pipe_fds) != 0) throw std::runtime_error("cannot make a pipe for sbatch");
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, pipe_fds[1], STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&actions, pipe_fds[1], STDERR_FILENO);
  posix_spawn_file_actions_addclose(&actions, pipe_fds[0]);
  std::vector<char*> args;
  for (const std::string& arg : argv) args.push_back(const_cast<char*>(arg.c_str()));
  args.push_back(nullptr);
  pid_t pid = 0;
  const int error = posix_spawnp(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(pipe_fds[1]);
  if (error != 0) {
    close(pipe_fds[0]);
    throw std::runtime_error("cannot start " + argv[0] + ": " + std::strerror(error) +
                             "; is Slurm installed here (or use --dry-run)?");
  }
  std::string output;
  char buffer[4096];
  for (ssize_t n; (n = read(pipe_fds[0], buffer, sizeof buffer)) > 0;)
    output.append(buffer, static_cast<std::size_t>(n));
  close(pipe_fds[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status), output};
}

std::string Submit(const std::vector<std::string>& argv) {
  auto [status, output] = Capture(argv);
  std::string command;
  for (const std::string& arg : argv) command += (command.empty() ? "" : " ") + arg;
  if (status != 0) throw std::runtime_error(command + " failed (exit " + std::to_string(status) + "): " + output);
  // --parsable prints "jobid" or "jobid;cluster".
  const std::string job = output.substr(0, output.find_first_of(";\n"));
  if (job.empty() || job.find_first_not_of("0123456789") != std::string::npos)
    throw std::runtime_error(command + " printed no job id: " + output);
  return job;
}

}  // namespace

std::string ArraySpec(const std::vector<std::size_t>& tasks) {
  std::string spec;
  for (std::size_t i = 0; i < tasks.size();) {
    std::size_t j = i;
    while (j + 1 < tasks.size() && tasks[j + 1] == tasks[j] + 1) ++j;
    spec += (spec.empty() ? "" : ",") + std::to_string(tasks[i]) + (j > i ? "-" + std::to_string(tasks[j]) : "");
    i = j + 1;
  }
  return spec;
}

SlurmScripts WriteSlurmScripts(const fs::path& dir, const fs::path& program, std::size_t total_runs,
                               const std::vector<std::size_t>& incomplete, const SlurmOptions& options) {
  if (options.chunk < 1)
    throw std::invalid_argument("--chunk must be at least 1, not " + std::to_string(options.chunk));
  if (options.cpus_per_task < 1)
    throw std::invalid_argument("--cpus-per-task must be at least 1, not " + std::to_string(options.cpus_per_task));
  const fs::path slurm = fs::absolute(dir) / "slurm";
  fs::create_directories(slurm / "logs");
  std::vector<std::size_t> tasks;
  for (const std::size_t run : incomplete) {
    const std::size_t task = run / static_cast<std::size_t>(options.chunk);
    if (tasks.empty() || tasks.back() != task) tasks.push_back(task);
  }
  SlurmScripts scripts{slurm / "array.sh", slurm / "aggregate.sh", ArraySpec(tasks)};
  const std::string logs = (slurm / "logs").string();
  const std::string chunk = std::to_string(options.chunk);
  std::string plugins;
  for (const std::string& plugin : options.plugins) plugins += " --plugin " + ShellQuoted(plugin);
  const std::string plugin_path =
      options.plugin_path.empty() ? "" : "export RLBRIDGE_PLUGIN_PATH=" + ShellQuoted(options.plugin_path) + "\n";
  WriteScript(scripts.array_script,
              Header("rlbridge-sweep", logs + "/task-%a.out", options) + "#SBATCH --array=" + scripts.array_spec +
                  "\n#SBATCH --cpus-per-task=" + std::to_string(options.cpus_per_task) + "\n" +
                  "# Task i runs runs [i*" + chunk + ", (i+1)*" + chunk + ") of " + std::to_string(total_runs) +
                  " in " + fs::absolute(dir).string() + "/sweep.json, skipping complete ones.\nset -eu\n" +
                  plugin_path + "exec " + ShellQuoted(program.string()) + " sweep-task " +
                  ShellQuoted(fs::absolute(dir).string()) + " --task \"$SLURM_ARRAY_TASK_ID\" --chunk " + chunk +
                  " --jobs \"${SLURM_CPUS_PER_TASK:-1}\"" + plugins + " --log " + ShellQuoted(logs) +
                  "\"/task-$SLURM_ARRAY_TASK_ID.out\"\n");
  WriteScript(scripts.aggregate_script,
              Header("rlbridge-sweep-aggregate", logs + "/aggregate.out", options) +
                  "# Submitted with --dependency=afterany on the array: it runs whatever the tasks' fate and lists\n"
                  "# the runs that did not complete with their logs.\nset -eu\n" +
                  "exec " + ShellQuoted(program.string()) + " aggregate " + ShellQuoted(fs::absolute(dir).string()) +
                  "\n");
  return scripts;
}

SlurmSubmission SubmitSlurmScripts(const SlurmScripts& scripts) {
  SlurmSubmission submission;
  const fs::path jobs = scripts.array_script.parent_path() / kSubmittedJobsFile;
  if (!scripts.array_spec.empty())
    submission.array_job = Submit({"sbatch", "--parsable", scripts.array_script.string()});
  std::vector<std::string> aggregate{"sbatch", "--parsable"};
  if (!submission.array_job.empty()) aggregate.push_back("--dependency=afterany:" + submission.array_job);
  aggregate.push_back(scripts.aggregate_script.string());
  submission.aggregate_job = Submit(aggregate);
  std::ofstream(jobs, std::ios::trunc) << (submission.array_job.empty() ? "" : submission.array_job + "\n")
                                       << submission.aggregate_job << "\n";
  return submission;
}

std::vector<std::string> StillQueuedJobs(const fs::path& dir) {
  std::ifstream file(fs::absolute(dir) / "slurm" / kSubmittedJobsFile);
  std::string ids;
  for (std::string line; std::getline(file, line);)
    if (!line.empty() && line.find_first_not_of("0123456789") == std::string::npos) ids += (ids.empty() ? "" : ",") + line;
  if (ids.empty()) return {};
  auto [status, output] = Capture({"squeue", "--noheader", "--format=%i",
                                   "--states=PENDING,RUNNING,SUSPENDED,COMPLETING,CONFIGURING", "--jobs=" + ids});
  // Jobs that ended long ago are unknown to slurmctld: squeue then fails saying so, and none runs.
  if (status != 0 && output.find("Invalid job id") != std::string::npos) return {};
  if (status != 0)
    throw std::runtime_error("cannot tell whether job(s) " + ids + " of " + dir.string() +
                             " still run: squeue --jobs=" + ids + " failed (exit " + std::to_string(status) +
                             "): " + output);
  std::vector<std::string> queued;
  std::istringstream lines(output);
  for (std::string line; std::getline(lines, line);) {
    line.erase(0, line.find_first_not_of(" \t"));
    line.erase(line.find_last_not_of(" \t\r") + 1);
    if (!line.empty()) queued.push_back(line);
  }
  return queued;
}

}  // namespace rlbridge::cli
