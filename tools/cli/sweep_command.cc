// `rlbridge sweep`: settings x seeds (core/runs/sweep_plan.h) into one folder, run here on --jobs
// threads (the default) or as a Slurm job array (slurm_launcher.h); `rlbridge sweep-task` is what
// an array task runs. Both skip runs whose manifest says complete, so the same command resumes.
//
// Each run is a child process (`rlbridge sweep-task DIR --run I`, sweep_child.h) started from one of
// --jobs threads: a run that hits a fatal signal then ends only itself, as "failed" with its log,
// and the sweep goes on. That costs an exec, dynamic loading and registry set-up per run
// (tests/bench/sweep_bench measures both ways), small against any run worth sweeping.
#include <sys/prctl.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <numeric>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "core/reporting/report_spec.h"
#include "core/runs/parallel_runs.h"
#include "core/runs/sweep_aggregate.h"
#include "core/runs/sweep_config.h"
#include "core/runs/sweep_runner.h"
#include "tools/cli/command.h"
#include "core/version.h"
#include "tools/cli/build_commit.h"
#include "tools/cli/output_folder.h"
#include "tools/cli/parameter_flags.h"
#include "tools/cli/plugins.h"
#include "tools/cli/setting_flags.h"
#include "tools/cli/slurm_launcher.h"
#include "tools/cli/sweep_child.h"
#include "tools/cli/stderr_log.h"
#include "tools/cli/stop_signals.h"


namespace rlbridge::cli {
namespace {

namespace fs = std::filesystem;


constexpr const char* kSweepFooter =
    R"(Settings: every --sweep PATH=V1,V2,... is an axis; the settings are the cartesian product of the
  axes (the last varying fastest), crossed with each explicit setting of the config file's
  "sweep": {"settings": [{"agent.beta": 0.1}, ...], "values": {"env.grid_type": ["simple", "cichosz-phd"]}}.
  Everything else is `rlbridge run`'s: --agent/--env/--param/--agent.NAME V/--report/--config.

Seeds: run k of a setting uses a seed hashed from --seed, the setting's fully resolved parameters and k,
  not its place in the sweep; each run's manifest.json has the `rlbridge run` command repeating it alone.

Output (--out DIR, default runs/sweep-ENV-AGENT-YYYYmmdd-HHMMSS/): DIR/sweep.json (the plan),
  DIR/SETTING/seed-SEED/ per run (its reports, run.log, manifest.json written last), then
  DIR/SETTING/NAME-aggregate.{csv,tex} and DIR/summary.{csv,tex} (`rlbridge aggregate DIR`).
  The same command again resumes: complete runs are skipped, the rest redone. A DIR holding a
  different sweep is refused unless --overwrite (which deletes it first).

Slurm (--launcher slurm): DIR/slurm/array.sh (task i = runs [i*chunk, (i+1)*chunk), only tasks with
  unfinished runs) and DIR/slurm/aggregate.sh (--dependency=afterany), submitted with sbatch, their
  job ids kept in DIR/slurm/jobs; while squeue still lists one of them, submitting DIR again is refused
  (exit 2, naming them). --dry-run writes and prints the scripts only. DIR, this binary and any
  --plugin must be visible from every node; the tasks get the same --plugin and RLBRIDGE_PLUGIN_PATH.

Exit codes: 0 every run complete (or submitted), 1 a run failed, 2 bad input, 130/143 stopped.)";

struct SweepFlags : SettingFlags {
  std::vector<std::string> sweeps;
  int jobs = 0;
  std::string launcher = "local";
  SlurmOptions slurm;
  OutputFlags output;
  std::vector<std::string> plugins;
};

SweepIdentity ThisProgram() {
  char host[256] = {};
  gethostname(host, sizeof host - 1);
  return {RLBRIDGE_VERSION, RLBRIDGE_GIT_COMMIT, host};
}

// The config file's sweep, with `rlbridge run`'s settings of the same flags over its run settings.
SweepConfig ConfigFromFlags(const SweepFlags& flags, const CLI::App& command) {
  SweepConfig config;
  if (!flags.config_file.empty()) config = ReadSweepConfigFile(flags.config_file);
  RunSettings overrides = SettingsFromFlags(flags, command);
  config.run = Overlay(std::move(config.run), overrides);
  for (const std::string& text : flags.sweeps) config.axes.push_back(ParseSweepAxis(text));
  return config;
}

SweepFile PlanFrom(const SweepConfig& config) {
  if (config.run.agent.empty()) throw std::invalid_argument("no agent: give --agent NAME or \"agent\" in --config");
  if (config.run.environment.empty())
    throw std::invalid_argument("no environment: give --env NAME or \"env\" in --config");
  for (const std::string& text : config.run.reports)
    if (fs::path(ParseReportSpec(text).file).is_absolute())
      throw std::invalid_argument("--report \"" + text +
                                  "\": a sweep's reports go into each run's folder; give a relative file=");
  SweepSpec spec{config.run, config.settings, config.axes, config.run.runs.value_or(1), config.run.seed.value_or(0)};
  return {config.run, PlanSweep(spec)};
}

// Makes DIR hold `sweep`: a new folder, the same sweep again (resume), or --overwrite's fresh start.
fs::path PrepareSweepFolder(const SweepFlags& flags, const SweepFile& sweep) {
  const fs::path dir = flags.output.out.empty()
                           ? DefaultOutputPath("sweep-" + sweep.base.environment + "-" + sweep.base.agent)
                           : fs::path(flags.output.out);
  if (fs::exists(dir / kSweepFile)) {
    std::ifstream file(dir / kSweepFile, std::ios::binary);
    std::stringstream text;
    text << file.rdbuf();
    if (text.str() != SweepFileText(sweep)) {
      if (!flags.output.overwrite)
        throw std::invalid_argument((dir / kSweepFile).string() +
                                    " holds a different sweep (other settings, seeds or reports); give another --out, "
                                    "or --overwrite to delete that sweep's folder and start again");
      fs::remove_all(dir);
    }
  }
  fs::create_directories(dir);
  WriteSweepFile(dir, sweep);
  return dir;
}

// Prints one line per finished run; the per-run log is in its folder.
RunFinished ReportFinished(const SweepFile& sweep, std::size_t total) {
  auto done = std::make_shared<std::atomic<std::size_t>>(0);
  return [&sweep, total, done](std::size_t index, const RunManifest& manifest) {
    StderrLog().info("run {}/{} {}: {}{}", ++*done, total, sweep.runs[index].folder.string(), manifest.status,
                     manifest.error.empty() ? "" : ": " + manifest.error);
  };
}

int Finish(const SweepBatch& batch, const fs::path& dir) {
  if (const int signal_number = ReceivedStopSignal(); signal_number != 0) {
    std::cerr << "rlbridge sweep: stopped by " << (signal_number == SIGINT ? "SIGINT" : "SIGTERM")
              << "; run the same command again to finish the " << dir.string() << " sweep\n";
    return 128 + signal_number;
  }
  return batch.failed.empty() ? 0 : kExitFailed;
}

int RunLocally(const SweepFlags& flags, const SweepFile& sweep, const fs::path& dir) {
  std::vector<std::size_t> all(sweep.runs.size());
  std::iota(all.begin(), all.end(), std::size_t{0});
  const int jobs = flags.jobs > 0 ? flags.jobs : DefaultRunThreads(static_cast<int>(all.size()));
  StderrLog().info("rlbridge sweep: {} runs into {} on {} threads", all.size(), dir.string(), jobs);
  InstallStopSignalHandlers();
  const SweepBatch batch = RunSweepRuns(
      sweep, dir, all, jobs, ThisProgram(), [] { return ReceivedStopSignal() != 0; },
      ReportFinished(sweep, IncompleteRuns(sweep, dir).size()),
      ChildProcessRunner(sweep, dir, ThisProgram(), flags.plugins));
  StderrLog().info("rlbridge sweep: {} runs done now, {} complete before, {} failed", batch.completed.size(),
                   batch.skipped.size(), batch.failed.size());
  if (ReceivedStopSignal() == 0) {
    const SweepAggregateResult result = AggregateSweep(dir);
    StderrLog().info("rlbridge sweep: summary in {}", (dir / (std::string(kSummaryStem) + ".csv")).string());
    for (const UnfinishedRun& run : result.unfinished)
      std::cerr << "rlbridge sweep: " << run.folder.string() << " " << run.status
                << (run.error.empty() ? "" : ": " + run.error) << (run.log.empty() ? "" : "; log " + run.log.string())
                << "\n";
  }
  return Finish(batch, dir);
}

int LaunchOnSlurm(const SweepFlags& flags, const SweepFile& sweep, const fs::path& dir) {
  // A run of the last submission that is still queued or running has no manifest yet: submitting
  // again would run it twice, into the same folder.
  if (!flags.slurm.dry_run) {
    if (const std::vector<std::string> queued = StillQueuedJobs(dir); !queued.empty()) {
      std::string jobs;
      for (const std::string& job : queued) jobs += (jobs.empty() ? "" : ", ") + job;
      throw std::invalid_argument(dir.string() + " was submitted before and squeue still lists its job(s) " + jobs +
                                  "; submitting again would run their runs twice. Wait until they end (or scancel "
                                  "them), then run the same command again to submit what is left");
    }
  }
  const std::vector<std::size_t> incomplete = IncompleteRuns(sweep, dir);
  // The array tasks load the same plugins: each --plugin by its absolute path, and the plugin path
  // as it is here, whatever environment the cluster gives a job.
  SlurmOptions options = flags.slurm;
  for (const std::string& plugin : flags.plugins) options.plugins.push_back(fs::absolute(plugin).string());
  if (const char* search_path = std::getenv("RLBRIDGE_PLUGIN_PATH")) options.plugin_path = search_path;
  const SlurmScripts scripts =
      WriteSlurmScripts(dir, fs::read_symlink("/proc/self/exe"), sweep.runs.size(), incomplete, options);
  if (flags.slurm.dry_run) {
    for (const fs::path& script : {scripts.array_script, scripts.aggregate_script}) {
      std::ifstream file(script);
      std::cout << "# " << script.string() << "\n" << file.rdbuf() << "\n";
    }
    std::cout << "# not submitted (--dry-run): sbatch " << scripts.array_script.string()
              << ", then sbatch --dependency=afterany:JOB " << scripts.aggregate_script.string() << "\n";
    return 0;
  }
  const SlurmSubmission submission = SubmitSlurmScripts(scripts);
  if (submission.array_job.empty())
    StderrLog().info("rlbridge sweep: every run is complete; submitted only the aggregate job");
  else
    StderrLog().info("rlbridge sweep: {} unfinished runs as job array {} (tasks {})", incomplete.size(),
                     submission.array_job, scripts.array_spec);
  // stdout: the job ids, for scripts that wait on them.
  std::cout << "array " << (submission.array_job.empty() ? "-" : submission.array_job) << "\naggregate "
            << submission.aggregate_job << "\n";
  return 0;
}

int Sweep(const SweepFlags& flags, const CLI::App& command) {
  SweepFile sweep;
  fs::path dir;
  try {
    LoadPlugins(flags.plugins);
    sweep = PlanFrom(ConfigFromFlags(flags, command));
    CheckSweepSettings(sweep);
    dir = PrepareSweepFolder(flags, sweep);
  } catch (const std::exception& e) {  // unknown names, bad axes, config files, a different sweep in DIR
    std::cerr << "rlbridge sweep: " << e.what() << "\n";
    return kExitBadInput;
  }
  try {
    return flags.launcher == "slurm" ? LaunchOnSlurm(flags, sweep, dir) : RunLocally(flags, sweep, dir);
  } catch (const std::invalid_argument& e) {
    std::cerr << "rlbridge sweep: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {  // sbatch refused, a report that cannot be aggregated
    std::cerr << "rlbridge sweep: " << e.what() << "\n";
    return kExitFailed;
  }
}

void AddSweepCommand(CLI::App& root, int& exit_code) {
  auto flags = std::make_shared<SweepFlags>();
  CLI::App* command = root.add_subcommand("sweep", "run settings x seeds into one resumable folder, here or on Slurm");
  command->allow_extras();  // --agent.NAME VALUE and friends (parameter_flags.h)
  command->footer(std::string(kSweepFooter) + "\n\n" + kPluginFooter);
  command->add_option("--sweep", flags->sweeps, "PATH=V1,V2,...: an axis of the sweep, repeatable (cartesian product)");
  command->add_option("--env", flags->environment, "environment name (`rlbridge list`)");
  command->add_option("--agent", flags->agent, "agent name (`rlbridge list`)");
  command->add_option("--episodes", flags->episodes, "episodes per run; 0 = unlimited (experiment.episodes)");
  command->add_option("--max-steps", flags->max_steps, "step limit per episode; 0 = unlimited");
  command->add_option("--total-steps", flags->total_steps, "step limit per run; 0 = unlimited");
  command->add_option("--seed", flags->seed, "master seed (default 0); each run's seed is hashed from it");
  command->add_option("--runs", flags->runs, "seeds per setting (default 1)")->check(CLI::PositiveNumber);
  command->add_option("--report", flags->reports, "report spec, repeatable (`rlbridge run --help`)");
  command->add_option("--config", flags->config_file, "JSON config file: `rlbridge run`'s, plus \"sweep\"");
  command->add_option("--param", flags->parameters, "parameter PATH=VALUE for every setting, repeatable");
  command->add_option("--jobs", flags->jobs, "local runs at a time (default: min(runs, cores))")
      ->check(CLI::PositiveNumber);
  command->add_option("--launcher", flags->launcher, "local (default) or slurm")
      ->check(CLI::IsMember({"local", "slurm"}));
  command->add_option("--partition", flags->slurm.partition, "Slurm partition (default: the cluster's)");
  command->add_option("--time", flags->slurm.time, "Slurm time limit per array task, e.g. 02:00:00");
  command
      ->add_option("--cpus-per-task", flags->slurm.cpus_per_task, "Slurm CPUs per task = threads per task (default 1)")
      ->check(CLI::PositiveNumber);
  command->add_option("--chunk", flags->slurm.chunk, "runs per Slurm array task (default 1)")
      ->check(CLI::PositiveNumber);
  command->add_option("--sbatch-arg", flags->slurm.sbatch_args, "extra #SBATCH line, repeatable (--mem=4G)");
  command->add_flag("--dry-run", flags->slurm.dry_run,
                    "with --launcher slurm: write and print the scripts, submit nothing");
  AddOutputFlags(*command, flags->output);
  for (CLI::Option* option : command->get_options())
    if (option->get_name() != "--report" && option->get_name() != "--param" && option->get_name() != "--sweep" &&
        option->get_name() != "--sbatch-arg")
      option->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  AddPluginFlag(*command, flags->plugins);  // after: repeatable, every file loads
  command->callback([flags, command, &exit_code] { exit_code = Sweep(*flags, *command); });
}

struct TaskFlags {
  std::string dir;
  std::optional<std::size_t> task;
  std::optional<std::size_t> run;
  int chunk = 1;
  int jobs = 1;
  std::string log;
  std::vector<std::string> plugins;
};

// --run I: the child process of one run (sweep_child.h), in this process, whatever its manifest said.
int RunHere(const SweepFile& sweep, const TaskFlags& flags) {
  if (*flags.run >= sweep.runs.size()) {
    std::cerr << "rlbridge sweep-task: --run " << *flags.run << " is not in the " << sweep.runs.size() << " runs of "
              << flags.dir << "\n";
    return kExitBadInput;
  }
  InstallStopSignalHandlers();
  // A sweep killed outright takes its runs with it (each stops between steps, as on SIGTERM).
  prctl(PR_SET_PDEATHSIG, SIGTERM);
  const RunManifest manifest =
      RunSweepRun(sweep, *flags.run, flags.dir, ThisProgram(), [] { return ReceivedStopSignal() != 0; });
  return manifest.exit_status;
}

// One Slurm array task (or any share of a sweep): runs [task*chunk, (task+1)*chunk) that are not complete.
int SweepTask(const TaskFlags& flags) {
  SweepFile sweep;
  try {
    LoadPlugins(flags.plugins);
    sweep = ReadSweepFile(flags.dir);
  } catch (const std::exception& e) {
    std::cerr << "rlbridge sweep-task: " << e.what() << "\n";
    return kExitBadInput;
  }
  if (flags.run) return RunHere(sweep, flags);
  if (!flags.task) {
    std::cerr << "rlbridge sweep-task: give --task N (an array task's share) or --run I (one run, here)\n";
    return kExitBadInput;
  }
  const std::size_t first = *flags.task * static_cast<std::size_t>(flags.chunk);
  if (first >= sweep.runs.size()) {
    std::cerr << "rlbridge sweep-task: task " << *flags.task << " x chunk " << flags.chunk << " starts past the "
              << sweep.runs.size() << " runs of " << flags.dir << "\n";
    return kExitBadInput;
  }
  std::vector<std::size_t> indices;
  for (std::size_t i = first; i < std::min(sweep.runs.size(), first + static_cast<std::size_t>(flags.chunk)); ++i) {
    indices.push_back(i);
    if (flags.log.empty() || RunIsComplete(fs::path(flags.dir) / sweep.runs[i].folder)) continue;
    // Where this attempt's output goes, for `rlbridge aggregate` to point at if the task dies.
    fs::create_directories(fs::path(flags.dir) / sweep.runs[i].folder);
    std::ofstream(fs::path(flags.dir) / sweep.runs[i].folder / kRunLogFile, std::ios::app)
        << UtcTimestamp() << " task " << *flags.task << " on " << ThisProgram().host << ": output in " << flags.log
        << "\n";
  }
  InstallStopSignalHandlers();
  const SweepBatch batch = RunSweepRuns(
      sweep, flags.dir, indices, flags.jobs, ThisProgram(), [] { return ReceivedStopSignal() != 0; },
      ReportFinished(sweep, indices.size()), ChildProcessRunner(sweep, flags.dir, ThisProgram(), flags.plugins));
  StderrLog().info("rlbridge sweep-task {}: {} runs done, {} complete before, {} failed", *flags.task,
                   batch.completed.size(), batch.skipped.size(), batch.failed.size());
  return Finish(batch, flags.dir);
}

void AddSweepTaskCommand(CLI::App& root, int& exit_code) {
  auto flags = std::make_shared<TaskFlags>();
  CLI::App* command = root.add_subcommand("sweep-task", "run one Slurm array task's share of a sweep folder");
  command->add_option("dir", flags->dir, "the sweep folder (holding sweep.json)")->required();
  command->add_option("--task", flags->task, "task index (SLURM_ARRAY_TASK_ID)");
  command->add_option("--run", flags->run, "run only this run (index in sweep.json), in this process; what each "
                                           "run's child process is")->excludes("--task");
  command->add_option("--chunk", flags->chunk, "runs per task")->check(CLI::PositiveNumber);
  command->add_option("--jobs", flags->jobs, "runs at a time (default 1)")->check(CLI::PositiveNumber);
  command->add_option("--log", flags->log, "this task's output file, noted in each run's run.log");
  AddPluginFlag(*command, flags->plugins);
  command->footer(kPluginFooter);
  command->callback([flags, &exit_code] { exit_code = SweepTask(*flags); });
}

}  // namespace
}  // namespace rlbridge::cli

RLBRIDGE_COMMAND(rlbridge::cli::AddSweepCommand);
RLBRIDGE_COMMAND(rlbridge::cli::AddSweepTaskCommand);
