#include "tools/cli/bench_loopback.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace rlbridge::cli {

namespace {

using Clock = std::chrono::steady_clock;
constexpr std::size_t kFrameBytes = 8;  // one RL-Glue header with an empty payload
constexpr int kWarmUp = 200;

[[noreturn]] void Fail(const std::string& what) { throw std::runtime_error(what + ": " + std::strerror(errno)); }

// A file descriptor closed on scope exit.
struct Socket {
  int fd = -1;
  explicit Socket(int f) : fd(f) {
    if (fd < 0) Fail("socket");
  }
  ~Socket() {
    if (fd >= 0) ::close(fd);
  }
  Socket(const Socket&) = delete;
  Socket& operator=(const Socket&) = delete;
};

void NoDelay(int fd) {
  const int one = 1;
  if (::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one) != 0) Fail("TCP_NODELAY");
}

bool ReadExactly(int fd, std::uint8_t* into, std::size_t n) {
  while (n > 0) {
    const ssize_t got = ::recv(fd, into, n, 0);
    if (got <= 0) return false;
    into += got;
    n -= static_cast<std::size_t>(got);
  }
  return true;
}

void WriteFrame(int fd, const std::uint8_t* frame) {
  if (::send(fd, frame, kFrameBytes, MSG_NOSIGNAL) != static_cast<ssize_t>(kFrameBytes)) Fail("send");
}

}  // namespace

RoundTrip MeasureLoopbackRoundTrip(int round_trips) {
  Socket listener(::socket(AF_INET, SOCK_STREAM, 0));
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::bind(listener.fd, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0) Fail("bind");
  if (::listen(listener.fd, 1) != 0) Fail("listen");
  socklen_t length = sizeof address;
  ::getsockname(listener.fd, reinterpret_cast<sockaddr*>(&address), &length);

  Socket client(::socket(AF_INET, SOCK_STREAM, 0));
  if (::connect(client.fd, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0) Fail("connect");
  Socket server(::accept(listener.fd, nullptr, nullptr));
  NoDelay(client.fd);
  NoDelay(server.fd);

  std::thread echo([fd = server.fd] {
    std::uint8_t frame[kFrameBytes];
    while (ReadExactly(fd, frame, kFrameBytes)) WriteFrame(fd, frame);
  });

  std::uint8_t frame[kFrameBytes] = {0, 0, 0, 22, 0, 0, 0, 0};  // kRLStep, empty payload
  std::vector<std::chrono::nanoseconds> samples;
  samples.reserve(static_cast<std::size_t>(round_trips));
  const auto one_round_trip = [&] {
    WriteFrame(client.fd, frame);
    if (!ReadExactly(client.fd, frame, kFrameBytes)) Fail("echo closed");
  };
  for (int i = 0; i < kWarmUp; ++i) one_round_trip();
  const auto started = Clock::now();
  for (int i = 0; i < round_trips; ++i) {
    const auto before = Clock::now();
    one_round_trip();
    samples.push_back(Clock::now() - before);
  }
  const auto total = Clock::now() - started;
  ::shutdown(client.fd, SHUT_WR);  // ends the echo thread's read loop
  echo.join();

  std::nth_element(samples.begin(), samples.begin() + static_cast<std::ptrdiff_t>(samples.size() / 2), samples.end());
  return {.mean = std::chrono::duration_cast<std::chrono::nanoseconds>(total) / round_trips,
          .median = samples[samples.size() / 2]};
}

}  // namespace rlbridge::cli
