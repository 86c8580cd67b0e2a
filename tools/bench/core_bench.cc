// rlbridge_core_bench: what `rlbridge core` itself costs, measured on a spawned core with minimal
// raw-socket peers (blocking sockets, pre-encoded replies), so the clients add as little CPU as
// possible to the machine the core shares with them. It asserts nothing; it prints figures.
//
//   rlbridge_core_bench soak  RLBRIDGE [--steps 10000000]
//     one session of that many RL_steps; the core's RSS (VmRSS) at 10^3, 10^4, ... steps.
//   rlbridge_core_bench scale RLBRIDGE [--steps 200000] [--sessions 1,2,4,8] [--threads N]
//     for each count, a fresh core with one port per session (--port 0 repeated) and --threads N
//     (default: the core's own default); aggregate steps/s (wall) and the core's CPU per relayed
//     step (user+system from wait4 after SIGTERM, startup included, i.e. slightly high).
#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <signal.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "codec/wire/encoder.h"

extern char** environ;

namespace {

using Bytes = std::vector<std::uint8_t>;
using Clock = std::chrono::steady_clock;
namespace wire = rlbridge::wire;

[[noreturn]] void Fail(const std::string& what) { throw std::runtime_error(what); }

Bytes Copy(std::span<const std::uint8_t> frame) { return {frame.begin(), frame.end()}; }

// ---- the spawned core

class Core {
 public:
  Core(const std::string& binary, const std::vector<std::string>& arguments, int ports) {
    std::vector<std::string> argv{binary, "core"};
    argv.insert(argv.end(), arguments.begin(), arguments.end());
    int fds[2];
    if (::pipe2(fds, O_CLOEXEC) != 0) Fail("pipe2 failed");
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, fds[1], STDOUT_FILENO);
    posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);  // a log line per session
    std::vector<char*> args;
    for (auto& a : argv) args.push_back(a.data());
    args.push_back(nullptr);
    if (::posix_spawn(&pid_, binary.c_str(), &actions, nullptr, args.data(), environ) != 0) Fail("cannot start " + binary);
    posix_spawn_file_actions_destroy(&actions);
    ::close(fds[1]);
    stdout_ = ::fdopen(fds[0], "r");
    char line[256];
    const std::string ready = "RL-Glue is listening for connections on port=";
    while (static_cast<int>(ports_.size()) < ports && std::fgets(line, sizeof line, stdout_)) {
      if (std::strncmp(line, ready.c_str(), ready.size()) == 0) {
        ports_.push_back(static_cast<std::uint16_t>(std::atoi(line + ready.size())));
      }
    }
    if (static_cast<int>(ports_.size()) < ports) Fail("the core printed " + std::to_string(ports_.size()) + " ports");
  }
  ~Core() {
    if (pid_ > 0) Stop();
    if (stdout_) std::fclose(stdout_);
  }

  const std::vector<std::uint16_t>& ports() const { return ports_; }

  long RssKiB() const {
    std::ifstream status("/proc/" + std::to_string(pid_) + "/status");
    for (std::string line; std::getline(status, line);) {
      if (line.rfind("VmRSS:", 0) == 0) return std::atol(line.c_str() + 6);
    }
    return -1;
  }

  // SIGTERM, then the child's own CPU time in seconds (user, system).
  std::pair<double, double> Stop() {
    ::kill(pid_, SIGTERM);
    int status = 0;
    rusage usage{};
    ::wait4(pid_, &status, 0, &usage);
    pid_ = -1;
    auto seconds = [](const timeval& t) { return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec); };
    return {seconds(usage.ru_utime), seconds(usage.ru_stime)};
  }

 private:
  pid_t pid_ = -1;
  FILE* stdout_ = nullptr;
  std::vector<std::uint16_t> ports_;
};

// ---- raw blocking peers

class Socket {
 public:
  explicit Socket(std::uint16_t port) {
    fd_ = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_port = htons(port);
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    if (::connect(fd_, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0) Fail("connect failed");
    int one = 1;
    ::setsockopt(fd_, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
  }
  ~Socket() { ::close(fd_); }
  Socket(const Socket&) = delete;
  Socket& operator=(const Socket&) = delete;

  void Send(std::span<const std::uint8_t> bytes) {
    if (::send(fd_, bytes.data(), bytes.size(), MSG_NOSIGNAL) != static_cast<ssize_t>(bytes.size())) Fail("send failed");
  }
  // The code of the next frame (its payload is read and dropped), or -1 at the end of the stream.
  std::int32_t Receive() {
    std::uint8_t header[8];
    if (!ReadExactly(header, 8)) return -1;
    const std::int32_t code = static_cast<std::int32_t>(ntohl(Load(header)));
    std::uint32_t length = ntohl(Load(header + 4));
    std::uint8_t sink[4096];
    while (length > 0) {
      const std::uint32_t chunk = std::min<std::uint32_t>(length, sizeof sink);
      if (!ReadExactly(sink, chunk)) return -1;
      length -= chunk;
    }
    return code;
  }

 private:
  static std::uint32_t Load(const std::uint8_t* p) {
    std::uint32_t v;
    std::memcpy(&v, p, 4);
    return v;
  }
  bool ReadExactly(std::uint8_t* out, std::size_t n) {
    while (n > 0) {
      const ssize_t got = ::recv(fd_, out, n, 0);
      if (got <= 0) return false;
      out += got;
      n -= static_cast<std::size_t>(got);
    }
    return true;
  }
  int fd_ = -1;
};

wire::AbstractType Observation() { return {.ints = {1, 2, 3, 4, 5}, .doubles = {0.1, 0.2, 0.3, 0.4, 0.5}, .chars = {}}; }
wire::AbstractType Action() { return {.ints = {1}, .doubles = {}, .chars = {}}; }

// Answers every request with a fixed frame until kRLTerm or the close.
void Serve(std::uint16_t port, wire::Role role, const std::string& session, std::atomic<bool>& failed) {
  try {
    wire::Encoder encoder;
    Socket socket(port);
    socket.Send(encoder.Encode(wire::Connect{wire::ToInt(wire::ConnectionCode(role)), session}));
    std::vector<std::pair<std::int32_t, Bytes>> replies;
    auto add = [&](const auto& message) { replies.emplace_back(wire::ToInt(message.kCode), Copy(encoder.Encode(message))); };
    if (role == wire::Role::kEnvironment) {
      add(wire::EnvInitTaskSpec{"VERSION RL-Glue-3.0 PROBLEMTYPE episodic OBSERVATIONS INTS (5 0 9) DOUBLES (5 0 1) ACTIONS INTS (0 1)"});
      add(wire::EnvStartObservation{Observation()});
      add(wire::EnvStepResult{0, 1.0, Observation()});
      add(wire::EnvCleanupDone{});
    } else {
      add(wire::AgentInitDone{});
      add(wire::AgentStartAction{Action()});
      add(wire::AgentStepAction{Action()});
      add(wire::AgentEndDone{});
      add(wire::AgentCleanupDone{});
    }
    for (;;) {
      const std::int32_t code = socket.Receive();
      if (code < 0 || code == wire::ToInt(wire::Code::kRLTerm)) return;
      bool answered = false;
      for (const auto& [reply_code, frame] : replies) {
        if (reply_code != code) continue;
        socket.Send(frame);
        answered = true;
        break;
      }
      if (!answered) Fail("no reply for code " + std::to_string(code));
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "peer: %s\n", e.what());
    failed = true;
  }
}

// RL_init, RL_start, `steps` RL_steps (calling `at_step` after each), RL_cleanup, close.
void Experiment(std::uint16_t port, const std::string& session, std::int64_t steps,
                const std::function<void(std::int64_t)>& at_step, std::atomic<bool>& failed) {
  try {
    wire::Encoder encoder;
    Socket socket(port);
    socket.Send(encoder.Encode(wire::Connect{wire::ToInt(wire::Code::kExperimentConnection), session}));
    auto call = [&](wire::Code code) {
      socket.Send(encoder.EncodeEmpty(code));
      if (socket.Receive() != wire::ToInt(code)) Fail("no reply to code " + std::to_string(wire::ToInt(code)));
    };
    call(wire::Code::kRLInit);
    call(wire::Code::kRLStart);
    const Bytes step = Copy(encoder.EncodeEmpty(wire::Code::kRLStep));
    for (std::int64_t i = 1; i <= steps; ++i) {
      socket.Send(step);
      if (socket.Receive() != wire::ToInt(wire::Code::kRLStep)) Fail("no reply to RL_step " + std::to_string(i));
      if (at_step) at_step(i);
    }
    call(wire::Code::kRLCleanup);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "experiment: %s\n", e.what());
    failed = true;
  }
}

struct Run {
  double seconds = 0;
  bool failed = false;
};

// `sessions` sessions at once; session i uses ports[i % ports.size()] and the name "bench-i"
// when several share a port.
Run RunSessions(const std::vector<std::uint16_t>& ports, int sessions, std::int64_t steps,
                const std::function<void(std::int64_t)>& at_step) {
  std::atomic<bool> failed{false};
  std::vector<std::thread> threads;
  const auto start = Clock::now();
  for (int i = 0; i < sessions; ++i) {
    const std::uint16_t port = ports[static_cast<std::size_t>(i) % ports.size()];
    const std::string name = static_cast<int>(ports.size()) >= sessions ? "" : "session=bench-" + std::to_string(i);
    threads.emplace_back(Serve, port, wire::Role::kEnvironment, name, std::ref(failed));
    threads.emplace_back(Serve, port, wire::Role::kAgent, name, std::ref(failed));
    threads.emplace_back(Experiment, port, name, steps, i == 0 ? at_step : nullptr, std::ref(failed));
  }
  for (auto& t : threads) t.join();
  return {std::chrono::duration<double>(Clock::now() - start).count(), failed.load()};
}

std::int64_t FlagValue(int argc, char** argv, const std::string& flag, std::int64_t fallback) {
  for (int i = 3; i + 1 < argc; ++i) {
    if (argv[i] == flag) return std::atoll(argv[i + 1]);
  }
  return fallback;
}

std::string FlagText(int argc, char** argv, const std::string& flag, const std::string& fallback) {
  for (int i = 3; i + 1 < argc; ++i) {
    if (argv[i] == flag) return argv[i + 1];
  }
  return fallback;
}

int Soak(const std::string& binary, std::int64_t steps) {
  Core core(binary, {"--port", "0"}, 1);
  std::printf("soak: %lld steps through one session; core RSS at start %ld KiB\n", static_cast<long long>(steps),
              core.RssKiB());
  std::int64_t next = 1000;
  const auto start = Clock::now();
  const Run run = RunSessions(core.ports(), 1, steps, [&](std::int64_t step) {
    if (step != next && step != steps) return;
    const double s = std::chrono::duration<double>(Clock::now() - start).count();
    std::printf("  after %10lld steps: core RSS %6ld KiB  (%.0f s, %.0f steps/s)\n", static_cast<long long>(step),
                core.RssKiB(), s, static_cast<double>(step) / s);
    std::fflush(stdout);
    if (step == next) next *= 10;
  });
  const auto [user, system] = core.Stop();
  std::printf("soak: %s in %.1f s; core CPU %.2f us/step (user %.1f s, system %.1f s)\n", run.failed ? "FAILED" : "done",
              run.seconds, 1e6 * (user + system) / static_cast<double>(steps), user, system);
  return run.failed ? 1 : 0;
}

int Scale(const std::string& binary, std::int64_t steps, const std::string& counts, const std::string& threads) {
  std::printf("scale: %lld RL_steps per session, one port per session, hardware threads %u, --threads %s\n",
              static_cast<long long>(steps), std::thread::hardware_concurrency(), threads.empty() ? "(default)" : threads.c_str());
  std::printf("  sessions  aggregate steps/s  core CPU us/step (user+sys)\n");
  for (std::size_t at = 0; at < counts.size();) {
    const std::size_t comma = counts.find(',', at);
    const int sessions = std::atoi(counts.substr(at, comma - at).c_str());
    at = comma == std::string::npos ? counts.size() : comma + 1;
    std::vector<std::string> arguments;
    for (int i = 0; i < sessions; ++i) arguments.insert(arguments.end(), {"--port", "0"});
    if (!threads.empty()) arguments.insert(arguments.end(), {"--threads", threads});
    Core core(binary, arguments, sessions);
    const Run run = RunSessions(core.ports(), sessions, steps, nullptr);
    const auto [user, system] = core.Stop();
    const double total = static_cast<double>(steps) * sessions;
    std::printf("  %8d  %17.0f  %6.2f (%.2f + %.2f)%s\n", sessions, total / run.seconds, 1e6 * (user + system) / total,
                1e6 * user / total, 1e6 * system / total, run.failed ? "  FAILED" : "");
    std::fflush(stdout);
    if (run.failed) return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr,
                 "usage: %s soak RLBRIDGE [--steps N]\n"
                 "       %s scale RLBRIDGE [--steps N] [--sessions 1,2,4,8] [--threads N]\n",
                 argv[0], argv[0]);
    return 2;
  }
  const std::string mode = argv[1], binary = argv[2];
  try {
    if (mode == "soak") return Soak(binary, FlagValue(argc, argv, "--steps", 10'000'000));
    if (mode == "scale") {
      return Scale(binary, FlagValue(argc, argv, "--steps", 200'000), FlagText(argc, argv, "--sessions", "1,2,4,8"),
                   FlagText(argc, argv, "--threads", ""));
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rlbridge_core_bench: %s\n", e.what());
    return 1;
  }
  std::fprintf(stderr, "unknown mode '%s'\n", mode.c_str());
  return 2;
}
