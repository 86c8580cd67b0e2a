#include "tools/cli/bench_session.h"

#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <barrier>
#include <cstring>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <vector>

#include "codec/client/agent_client.h"
#include "codec/client/environment_client.h"
#include "codec/client/experiment.h"
#include "codec/net/core_server.h"

extern char** environ;

namespace rlbridge::cli {

namespace {

using Clock = std::chrono::steady_clock;

// Never terminal; the observation is filled once and only its first int changes, so the figure
// is the cost of moving the bytes, not of making them.
class BenchEnvironment final : public client::EnvironmentHandler {
 public:
  explicit BenchEnvironment(ObservationSize size) {
    observation_.ints.assign(static_cast<std::size_t>(size.ints), 7);
    observation_.doubles.assign(static_cast<std::size_t>(size.doubles), 0.5);
  }
  std::string EnvInit() override { return "VERSION RL-Glue-3.0 PROBLEMTYPE continuing"; }
  wire::AbstractTypeView EnvStart() override { return observation_; }
  client::EnvStepOutcome EnvStep(const wire::AbstractType&) override {
    if (!observation_.ints.empty()) ++observation_.ints[0];
    return {.terminal = 0, .reward = 1.0, .observation = observation_};
  }

 private:
  wire::AbstractType observation_;
};

class BenchAgent final : public client::AgentHandler {
 public:
  void AgentInit(std::string_view) override {}
  wire::AbstractTypeView AgentStart(const wire::AbstractType&) override { return action_; }
  wire::AbstractTypeView AgentStep(double, const wire::AbstractType&) override { return action_; }
  void AgentEnd(double) override {}

 private:
  wire::AbstractType action_{.ints = {1}, .doubles = {}, .chars = {}};
};

struct BenchSession {
  BenchSession(std::uint16_t port, const std::string& name, ObservationSize size)
      : environment(size), experiment(Options(port, name)) {
    client::ConnectionOptions options = Options(port, name);
    environment_connection = client::ConnectEnvironment(options);
    agent_connection = client::ConnectAgent(options);
    experiment.Connect();
  }
  static client::ConnectionOptions Options(std::uint16_t port, const std::string& name) {
    client::ConnectionOptions options;
    options.port = port;
    options.session = name;
    options.max_connect_wait = std::chrono::seconds(10);
    return options;
  }
  BenchEnvironment environment;
  BenchAgent agent;
  client::Transport environment_connection, agent_connection;
  client::Experiment experiment;
};

}  // namespace

SpawnedCore::SpawnedCore() {
  int pipe_fds[2];
  if (::pipe(pipe_fds) != 0) throw std::runtime_error("pipe: " + std::string(std::strerror(errno)));
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, pipe_fds[1], STDOUT_FILENO);
  posix_spawn_file_actions_addclose(&actions, pipe_fds[0]);
  // Our own binary: the core the bench measures is the one built with it.
  std::vector<std::string> argv{"/proc/self/exe", "--log-level", "warn", "core", "--port", "0"};
  std::vector<char*> args;
  for (std::string& arg : argv) args.push_back(arg.data());
  args.push_back(nullptr);
  const int error = ::posix_spawn(&pid_, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(pipe_fds[1]);
  stdout_fd_ = pipe_fds[0];
  if (error != 0) throw std::runtime_error("cannot start `rlbridge core`: " + std::string(std::strerror(error)));

  const std::string ready = "RL-Glue is listening for connections on port=";
  std::string seen;
  const auto give_up_at = Clock::now() + std::chrono::seconds(10);
  while (port_ == 0) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(give_up_at - Clock::now());
    pollfd descriptor{.fd = stdout_fd_, .events = POLLIN, .revents = 0};
    char chunk[512];
    const ssize_t n = left.count() > 0 && ::poll(&descriptor, 1, static_cast<int>(left.count())) > 0
                          ? ::read(stdout_fd_, chunk, sizeof chunk)
                          : -1;
    if (n == 0) throw std::runtime_error("`rlbridge core --port 0` exited before printing its port (output: '" + seen + "')");
    if (n < 0) throw std::runtime_error("`rlbridge core --port 0` did not print its port within 10 s");
    seen.append(chunk, static_cast<std::size_t>(n));
    if (auto at = seen.find(ready); at != std::string::npos && seen.find('\n', at) != std::string::npos) {
      port_ = static_cast<std::uint16_t>(std::stoul(seen.substr(at + ready.size())));
    }
  }
  drain_ = std::thread([fd = stdout_fd_] {
    char chunk[4096];
    while (::read(fd, chunk, sizeof chunk) > 0) {
    }
  });
}

SpawnedCore::~SpawnedCore() {
  ::kill(pid_, SIGTERM);
  int status = 0;
  for (int i = 0; i < 200 && ::waitpid(pid_, &status, WNOHANG) == 0; ++i) ::usleep(10'000);
  if (::waitpid(pid_, &status, WNOHANG) == 0) {
    ::kill(pid_, SIGKILL);
    ::waitpid(pid_, &status, 0);
  }
  drain_.join();
  ::close(stdout_fd_);
}

InProcessCore::InProcessCore() {
  net::ServerOptions options;
  options.port = 0;
  server_ = std::make_unique<net::CoreServer>(options);
  port_ = server_->bound_port();
  thread_ = std::thread([this] { server_->Run(); });
}

InProcessCore::~InProcessCore() {
  server_->Stop();
  thread_.join();
}

StepsFigure MeasureSteps(std::uint16_t port, int sessions, ObservationSize size, int steps, int warm_up) {
  static std::atomic<int> run_number{0};
  const int run = ++run_number;
  std::vector<std::unique_ptr<BenchSession>> all;
  for (int i = 0; i < sessions; ++i) {
    all.push_back(std::make_unique<BenchSession>(port, "bench-" + std::to_string(run) + "-" + std::to_string(i), size));
  }

  std::mutex error_mutex;
  std::string first_error;
  const auto keep_error = [&](const std::exception& e) {
    std::lock_guard lock(error_mutex);
    if (first_error.empty()) first_error = e.what();
  };
  std::vector<std::thread> threads;
  for (auto& session : all) {
    threads.emplace_back([&, s = session.get()] {
      try {
        client::RunEnvironment(s->environment_connection, s->environment);
      } catch (const std::exception& e) {
        keep_error(e);
      }
    });
    threads.emplace_back([&, s = session.get()] {
      try {
        client::RunAgent(s->agent_connection, s->agent);
      } catch (const std::exception& e) {
        keep_error(e);
      }
    });
  }

  // Every experiment warms up, then all start their timed steps together.
  std::barrier start_line(sessions + 1);
  Clock::time_point last_finish;
  std::mutex finish_mutex;
  for (auto& session : all) {
    threads.emplace_back([&, s = session.get()] {
      bool arrived = false;
      try {
        // RL_episode(n) runs RL_start and then n - 1 env steps inside the core (PROTOCOL.md §6) on
        // this never-terminal environment, so the experiment is out of the timed loop: each step is
        // the core's two round trips, env then agent.
        s->experiment.Init();
        s->experiment.Episode(static_cast<std::uint32_t>(warm_up) + 1);
        arrived = true;
        start_line.arrive_and_wait();
        s->experiment.Episode(static_cast<std::uint32_t>(steps) + 1);
        const auto now = Clock::now();
        std::lock_guard lock(finish_mutex);
        last_finish = std::max(last_finish, now);
      } catch (const std::exception& e) {
        keep_error(e);
        if (!arrived) start_line.arrive_and_drop();
      }
      s->experiment.Close();  // the core then sends kRLTerm to this session's env and agent
    });
  }
  start_line.arrive_and_wait();
  const auto started = Clock::now();
  for (std::thread& thread : threads) thread.join();
  if (!first_error.empty()) throw std::runtime_error(first_error);
  return {.sessions = sessions,
          .steps = static_cast<std::int64_t>(steps) * sessions,
          .elapsed = std::chrono::duration_cast<std::chrono::nanoseconds>(last_finish - started)};
}

}  // namespace rlbridge::cli
