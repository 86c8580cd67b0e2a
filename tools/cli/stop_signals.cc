#include "tools/cli/stop_signals.h"

#include <atomic>
#include <csignal>

namespace rlbridge::cli {
namespace {

// Lock-free, so a signal handler may store to it and the run threads read it.
std::atomic<int> received_signal{0};
static_assert(std::atomic<int>::is_always_lock_free);

extern "C" void OnStopSignal(int signal_number) {
  if (received_signal.load() != 0) {
    std::signal(signal_number, SIG_DFL);
    std::raise(signal_number);
    return;
  }
  received_signal.store(signal_number);
}

}  // namespace

void InstallStopSignalHandlers() {
  struct sigaction action {};
  action.sa_handler = OnStopSignal;
  sigemptyset(&action.sa_mask);
  // A blocking socket read (an experiment waiting for RL_episode's reply) resumes instead of
  // failing with EINTR; the stop is acted on once that reply is in, between episodes or steps.
  action.sa_flags = SA_RESTART;
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

int ReceivedStopSignal() { return received_signal.load(); }

}  // namespace rlbridge::cli
