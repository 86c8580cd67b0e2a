// Steps per second through a real `rlbridge core`: minimal environment, agent and experiment
// clients (codec/client), each on its own thread, for one or more concurrent sessions.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <thread>

namespace rlbridge::net {
class CoreServer;
}

namespace rlbridge::cli {

// `rlbridge core --port 0` as a child of this process (the binary we are running), ready once it
// has printed its port; stopped (SIGTERM, then SIGKILL) on destruction.
class SpawnedCore {
 public:
  SpawnedCore();
  ~SpawnedCore();
  SpawnedCore(const SpawnedCore&) = delete;
  SpawnedCore& operator=(const SpawnedCore&) = delete;
  std::uint16_t port() const { return port_; }

 private:
  pid_t pid_ = -1;
  int stdout_fd_ = -1;
  std::uint16_t port_ = 0;
  std::thread drain_;  // keeps reading the child's stdout so it never blocks on a full pipe
};

// net::CoreServer on an ephemeral loopback port, served on its own thread of this process.
class InProcessCore {
 public:
  InProcessCore();
  ~InProcessCore();  // Stop(), then joins the serving thread
  InProcessCore(const InProcessCore&) = delete;
  InProcessCore& operator=(const InProcessCore&) = delete;
  std::uint16_t port() const { return port_; }

 private:
  std::unique_ptr<net::CoreServer> server_;
  std::thread thread_;
  std::uint16_t port_ = 0;
};

struct ObservationSize {
  int ints = 5;
  int doubles = 5;
};

struct StepsFigure {
  int sessions = 1;
  std::int64_t steps = 0;             // timed env+agent steps (inside RL_episode) over all sessions
  std::chrono::nanoseconds elapsed{0};  // wall time from the common start to the last session's end
  double StepsPerSecond() const { return steps / (static_cast<double>(elapsed.count()) * 1e-9); }
  // Per step of one session: with k sessions in parallel each step takes k / (aggregate steps/s).
  double MicrosecondsPerStep() const { return 1e6 * sessions / StepsPerSecond(); }
};

// Runs `sessions` sessions at once, each doing `warm_up` untimed then `steps` timed steps, each
// batch as one RL_episode of a never-terminal environment. Throws std::runtime_error with the first client error.
StepsFigure MeasureSteps(std::uint16_t port, int sessions, ObservationSize size, int steps, int warm_up);

}  // namespace rlbridge::cli
