#include "tests/net/support/child_process.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <stdexcept>
#include <thread>

extern char** environ;

namespace rlbridge::testing {

using Clock = std::chrono::steady_clock;

namespace {

// The process groups of live children, readable from a signal handler (lock-free atomics, no
// allocation); 0 = a free slot.
constexpr std::size_t kMaxChildren = 256;
std::array<std::atomic<pid_t>, kMaxChildren> live_groups{};

struct PreviousAction {
  int signal_number;
  struct sigaction action;
};
constexpr std::array kFatalSignals = {SIGABRT, SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGTERM, SIGINT, SIGHUP};
std::array<PreviousAction, kFatalSignals.size()> previous_actions{};

void KillLiveGroups() {
  for (auto& group : live_groups) {
    const pid_t pgid = group.load();
    if (pgid > 0) ::kill(-pgid, SIGKILL);
  }
}

void OnFatalSignal(int signal_number) {
  KillLiveGroups();
  for (const PreviousAction& previous : previous_actions) {
    if (previous.signal_number != signal_number) continue;
    ::sigaction(signal_number, &previous.action, nullptr);
  }
  // A fault or abort() happens again (or continues) under the previous handler once we return,
  // with its own siginfo; an asynchronous signal must be raised again.
  if (signal_number == SIGTERM || signal_number == SIGINT || signal_number == SIGHUP) ::raise(signal_number);
}

void InstallCleanupOnce() {
  static std::once_flag once;
  std::call_once(once, [] {
    std::atexit(KillLiveGroups);
    for (std::size_t i = 0; i < kFatalSignals.size(); ++i) {
      struct sigaction action {};
      action.sa_handler = OnFatalSignal;
      sigemptyset(&action.sa_mask);
      previous_actions[i].signal_number = kFatalSignals[i];
      ::sigaction(kFatalSignals[i], &action, &previous_actions[i].action);
    }
  });
}

void RegisterGroup(pid_t pgid) {
  for (auto& group : live_groups) {
    pid_t free = 0;
    if (group.compare_exchange_strong(free, pgid)) return;
  }
}

void UnregisterGroup(pid_t pgid) {
  for (auto& group : live_groups) {
    pid_t expected = pgid;
    if (group.compare_exchange_strong(expected, 0)) return;
  }
}

}  // namespace

ChildProcess::ChildProcess(const std::vector<std::string>& argv) {
  int pipe_fds[2];
  if (::pipe2(pipe_fds, O_CLOEXEC) != 0) throw std::runtime_error(std::string("pipe2: ") + std::strerror(errno));
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, pipe_fds[1], STDOUT_FILENO);
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETPGROUP);
  posix_spawnattr_setpgroup(&attributes, 0);  // its own group, led by the child
  std::vector<char*> args;
  for (const std::string& arg : argv) args.push_back(const_cast<char*>(arg.c_str()));
  args.push_back(nullptr);
  InstallCleanupOnce();
  const int error = ::posix_spawn(&pid_, args[0], &actions, &attributes, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attributes);
  ::close(pipe_fds[1]);
  if (error != 0) {
    ::close(pipe_fds[0]);
    throw std::runtime_error("cannot start " + argv[0] + ": " + std::strerror(error));
  }
  stdout_fd_ = pipe_fds[0];
  RegisterGroup(pid_);
}

ChildProcess::~ChildProcess() {
  // The whole group, also when the child has exited: what it started may still run (a group
  // outlives its leader, so its id is not reused while anyone is in it).
  ::kill(-pid_, SIGKILL);
  if (Running()) {
    int status = 0;
    ::waitpid(pid_, &status, 0);
  }
  UnregisterGroup(pid_);
  if (forwarder_.joinable()) forwarder_.join();  // the pipe is at EOF once the child is gone
  if (stdout_fd_ >= 0) ::close(stdout_fd_);
}

void ChildProcess::ForwardStdoutToStderr() {
  forwarder_ = std::thread([fd = stdout_fd_, pending = std::move(pending_)] {
    if (!pending.empty()) (void)!::write(STDERR_FILENO, pending.data(), pending.size());
    char chunk[4096];
    for (ssize_t n; (n = ::read(fd, chunk, sizeof chunk)) > 0;) (void)!::write(STDERR_FILENO, chunk, static_cast<std::size_t>(n));
  });
}

std::optional<std::string> ChildProcess::ReadLine(std::chrono::milliseconds deadline) {
  const auto give_up_at = Clock::now() + deadline;
  for (;;) {
    if (auto newline = pending_.find('\n'); newline != std::string::npos) {
      std::string line = pending_.substr(0, newline);
      pending_.erase(0, newline + 1);
      return line;
    }
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(give_up_at - Clock::now());
    if (left.count() <= 0) return std::nullopt;
    pollfd descriptor{.fd = stdout_fd_, .events = POLLIN, .revents = 0};
    if (::poll(&descriptor, 1, static_cast<int>(left.count())) <= 0) continue;
    char chunk[4096];
    const ssize_t n = ::read(stdout_fd_, chunk, sizeof chunk);
    if (n <= 0) return std::nullopt;  // the child closed stdout (exited)
    pending_.append(chunk, static_cast<std::size_t>(n));
  }
}

std::optional<std::string> ChildProcess::WaitForLineStartingWith(const std::string& prefix,
                                                                 std::chrono::milliseconds deadline) {
  const auto give_up_at = Clock::now() + deadline;
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(give_up_at - Clock::now());
    if (left.count() <= 0) return std::nullopt;
    auto line = ReadLine(left);
    if (!line) return std::nullopt;
    if (line->rfind(prefix, 0) == 0) return line->substr(prefix.size());
  }
}

void ChildProcess::Signal(int signal_number) const { ::kill(pid_, signal_number); }

std::optional<int> ChildProcess::WaitForExit(std::chrono::milliseconds deadline) {
  if (exit_status_) return exit_status_;
  const auto give_up_at = Clock::now() + deadline;
  // Polling waitpid is the portable bounded wait for a child (no pidfd_open in older libcs); the
  // interval only bounds how late we notice, it is not part of any assertion.
  for (;;) {
    int status = 0;
    if (::waitpid(pid_, &status, WNOHANG) == pid_) {
      exit_status_ = status;
      return exit_status_;
    }
    if (Clock::now() >= give_up_at) return std::nullopt;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
}

bool ChildProcess::Running() {
  if (pid_ <= 0 || exit_status_) return false;
  int status = 0;
  if (::waitpid(pid_, &status, WNOHANG) == pid_) {
    exit_status_ = status;
    return false;
  }
  return true;
}

std::string DescribeWaitStatus(int status) {
  if (WIFEXITED(status)) return "exited with status " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status)) return "killed by signal " + std::to_string(WTERMSIG(status));
  return "stopped (status " + std::to_string(status) + ")";
}

}  // namespace rlbridge::testing
