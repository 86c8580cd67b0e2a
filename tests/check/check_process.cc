#include "tests/check/check_process.h"

#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <chrono>
#include <stdexcept>

namespace rlbridge::conformance::testing {

namespace {

// A guard against a test hanging the suite, not a timing assertion: every run here ends in
// seconds; only a bug in the checker (ignoring its own deadlines) would hit it.
constexpr std::chrono::seconds kGiveUp{180};

struct Child {
  pid_t pid = -1;
  int out = -1, err = -1;  // read ends of stdout / stderr, -1 when inherited or closed
};

Child Spawn(const std::vector<std::string>& argv, bool capture) {
  int out[2] = {-1, -1}, err[2] = {-1, -1};
  if (capture && (::pipe(out) != 0 || ::pipe(err) != 0)) throw std::runtime_error("pipe failed");
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    if (capture) {
      ::dup2(out[1], STDOUT_FILENO);
      ::dup2(err[1], STDERR_FILENO);
      ::close(out[0]), ::close(out[1]), ::close(err[0]), ::close(err[1]);
    }
    std::vector<char*> args;
    for (const std::string& arg : argv) args.push_back(const_cast<char*>(arg.c_str()));
    args.push_back(nullptr);
    ::execvp(args[0], args.data());
    ::_exit(127);
  }
  Child child{.pid = pid};
  if (capture) {
    ::close(out[1]), ::close(err[1]);
    child.out = out[0];
    child.err = err[0];
  }
  return child;
}

// Reads from both pipes into the strings until `done` says stop, both close, or the guard passes.
template <class Done>
void Pump(Child& child, std::string& out, std::string& err, Done done) {
  const auto give_up_at = std::chrono::steady_clock::now() + kGiveUp;
  while ((child.out >= 0 || child.err >= 0) && !done()) {
    std::array<pollfd, 2> fds{pollfd{child.out, POLLIN, 0}, pollfd{child.err, POLLIN, 0}};
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(give_up_at - std::chrono::steady_clock::now());
    if (left.count() <= 0) throw std::runtime_error("the checker neither finished nor closed its output in time");
    if (::poll(fds.data(), fds.size(), static_cast<int>(left.count())) < 0 && errno != EINTR)
      throw std::runtime_error("poll failed");
    for (int i = 0; i < 2; ++i) {
      int& fd = i == 0 ? child.out : child.err;
      if (fd < 0 || !(fds[i].revents & (POLLIN | POLLHUP | POLLERR))) continue;
      char buffer[65536];
      const ssize_t n = ::read(fd, buffer, sizeof buffer);
      if (n <= 0) {
        ::close(fd);
        fd = -1;
      } else {
        (i == 0 ? out : err).append(buffer, static_cast<std::size_t>(n));
      }
    }
  }
}

int WaitExit(pid_t pid) {
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

nlohmann::json CheckRun::Row(const std::string& name) const {
  if (report.is_object())
    for (const auto& row : report["checks"])
      if (row["name"] == name) return row;
  return nlohmann::json::object();
}

std::string CheckRun::Table() const {
  std::string text = "checker exit " + std::to_string(exit_code) + "\n";
  if (report.is_object())
    for (const auto& row : report["checks"])
      text += row["name"].get<std::string>() + "  " + row["result"].get<std::string>() + "  " +
              row["why"].get<std::string>() + "\n";
  return text + "checker stderr:\n" + checker_stderr;
}

CheckRun RunCheck(const std::string& role, const std::vector<std::string>& checker_flags,
                  const std::function<std::vector<std::string>(std::uint16_t)>& component) {
  std::vector<std::string> argv{RLBRIDGE_BINARY, "check", role, "--port", "0", "--json"};
  argv.insert(argv.end(), checker_flags.begin(), checker_flags.end());
  Child checker = Spawn(argv, /*capture=*/true);
  std::string out, err;
  const std::string marker = "rlbridge check listening on 127.0.0.1:";
  Pump(checker, out, err, [&] { return err.find(marker) != std::string::npos && err.find('\n', err.find(marker)) != std::string::npos; });
  CheckRun run;
  const std::size_t at = err.find(marker);
  if (at == std::string::npos) {
    run.exit_code = WaitExit(checker.pid);
    run.checker_stderr = err;
    return run;
  }
  const auto port = static_cast<std::uint16_t>(std::stoi(err.substr(at + marker.size())));
  Child peer = Spawn(component(port), /*capture=*/false);
  Pump(checker, out, err, [] { return false; });
  run.exit_code = WaitExit(checker.pid);
  run.checker_stderr = err;
  run.report = nlohmann::json::parse(out, nullptr, /*allow_exceptions=*/false);
  // The component has nothing left to talk to; one that hangs (a negative test) is ended here. Its
  // exit status is not part of any assertion, so ending a well-behaved one early is harmless.
  ::kill(peer.pid, SIGTERM);
  WaitExit(peer.pid);
  return run;
}

}  // namespace rlbridge::conformance::testing
