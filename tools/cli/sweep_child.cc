#include "tools/cli/sweep_child.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <thread>

#include "tools/cli/stop_signals.h"

extern char** environ;

namespace rlbridge::cli {
namespace {

namespace fs = std::filesystem;

// How a child that did not write its final manifest ended, for the failed one written for it.
std::string HowItDied(int status) {
  if (WIFSIGNALED(status)) {
    const int signal_number = WTERMSIG(status);
    const char* name = sigabbrev_np(signal_number);
    return "the run's process was killed by signal " + std::to_string(signal_number) + " (SIG" +
           (name ? name : "?") + ", " + strsignal(signal_number) + ")";
  }
  return "the run's process exited with status " + std::to_string(WEXITSTATUS(status)) +
         " before its manifest said how the run ended";
}

// Waits for the child, passing on the first stop signal this process gets (the child then stops
// between steps and writes a "stopped" manifest, as an in-process run would). Polls: a blocking
// waitpid would not notice the signal flag.
int WaitForChild(pid_t pid) {
  bool forwarded = false;
  for (;;) {
    int status = 0;
    const pid_t done = waitpid(pid, &status, WNOHANG);
    if (done == pid) return status;
    if (done < 0 && errno != EINTR) return 0;
    if (!forwarded && ReceivedStopSignal() != 0) {
      kill(pid, ReceivedStopSignal());
      forwarded = true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
}

}  // namespace

SweepRunner ChildProcessRunner(const SweepFile& sweep, const fs::path& dir, const SweepIdentity& identity,
                               std::vector<std::string> plugins) {
  const std::string program = fs::read_symlink("/proc/self/exe").string();
  return [&sweep, dir, identity, plugins = std::move(plugins), program](std::size_t index) {
    const fs::path folder = dir / sweep.runs.at(index).folder;
    fs::create_directories(folder);
    std::vector<std::string> argv{program, "sweep-task", dir.string(), "--run", std::to_string(index)};
    for (const std::string& plugin : plugins) argv.insert(argv.end(), {"--plugin", plugin});
    std::vector<char*> args;
    for (std::string& arg : argv) args.push_back(arg.data());
    args.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    const std::string log = (folder / kRunLogFile).string();
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
    pid_t pid = 0;
    // Its own process group: Ctrl-C at a terminal reaches only this process, which passes it on once.
    posix_spawnattr_t attributes;
    posix_spawnattr_init(&attributes);
    posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETPGROUP);
    posix_spawnattr_setpgroup(&attributes, 0);
    const int error = posix_spawn(&pid, program.c_str(), &actions, &attributes, args.data(), environ);
    posix_spawnattr_destroy(&attributes);
    posix_spawn_file_actions_destroy(&actions);
    if (error != 0)
      return RecordRunEnd(sweep, index, dir, identity, "failed",
                          "cannot start the run's process " + program + ": " + std::strerror(error));
    const int status = WaitForChild(pid);
    try {
      const auto manifest = ReadManifest(folder);
      if (manifest && manifest->status != "running" && WIFEXITED(status)) return *manifest;
    } catch (const std::runtime_error&) {  // a manifest that does not parse: the child's end is unknown
    }
    // A stop signal that reached the child twice (from us and from Slurm) ends it at once: stopped.
    const bool stopped = ReceivedStopSignal() != 0 && WIFSIGNALED(status) &&
                         (WTERMSIG(status) == SIGINT || WTERMSIG(status) == SIGTERM);
    return RecordRunEnd(sweep, index, dir, identity, stopped ? "stopped" : "failed",
                        HowItDied(status) + "; its output is in " + log);
  };
}

}  // namespace rlbridge::cli
