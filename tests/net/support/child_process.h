// A child process with its stdout on a pipe, for tests that start real binaries: read a line
// with a bounded wait (readiness without sleeping), kill it, collect its exit status.
//
// Each child leads its own process group, and the group (the child and anything it started) is
// killed when the ChildProcess goes away, and also when the test process dies without running
// destructors: at exit, and on SIGABRT/SIGSEGV/SIGBUS/SIGFPE/SIGILL/SIGTERM/SIGINT/SIGHUP (a
// handler installed with the first child, which then hands the signal to the handler before it,
// e.g. a sanitizer's). So an aborting test never leaves a core holding CTest's output pipe open
// until the test's timeout. Only SIGKILL of the test process itself is beyond reach.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace rlbridge::testing {

class ChildProcess {
 public:
  // Starts argv[0] with the given arguments; stderr is inherited so its logs show in test output.
  explicit ChildProcess(const std::vector<std::string>& argv);
  ~ChildProcess();  // kills (SIGKILL) the child's process group and reaps the child
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  // The next stdout line (without '\n'), or nullopt if stdout closed or `deadline` passed first.
  std::optional<std::string> ReadLine(std::chrono::milliseconds deadline);
  // Reads lines until one starts with `prefix`; returns the rest of that line.
  std::optional<std::string> WaitForLineStartingWith(const std::string& prefix, std::chrono::milliseconds deadline);

  void Signal(int signal_number) const;  // to the child alone, not its group
  // Waits for the exit and returns the raw waitpid status, or nullopt if still running at the
  // deadline (the caller fails the test; the destructor then kills the child).
  std::optional<int> WaitForExit(std::chrono::milliseconds deadline);
  bool Running();
  pid_t pid() const { return pid_; }

  // From now on copies the child's stdout to our stderr on a thread, so a chatty child never
  // blocks on a full pipe. ReadLine must not be called afterwards.
  void ForwardStdoutToStderr();

 private:
  pid_t pid_ = -1;
  int stdout_fd_ = -1;
  std::string pending_;  // bytes read past the last returned line
  std::optional<int> exit_status_;
  std::thread forwarder_;
};

// "exited with status 0", "killed by signal 9": for assertion messages.
std::string DescribeWaitStatus(int status);

}  // namespace rlbridge::testing
