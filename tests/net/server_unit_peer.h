// Helpers for the in-process CoreServer tests: the server on its own thread (port 0, ready as
// soon as it is constructed), a blocking scripted peer that speaks typed messages through
// codec/wire, and a log sink to read the server's log lines back.
#pragma once

#include <arpa/inet.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <sys/socket.h>
#include <unistd.h>

#include <spdlog/sinks/base_sink.h>
#include <spdlog/spdlog.h>

#include <cerrno>
#include <condition_variable>
#include <cstring>
#include <future>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "codec/net/core_server.h"
#include "codec/wire/encoder.h"
#include "codec/wire/frame_decoder.h"
#include "codec/wire/parse.h"

namespace rlbridge::net::testing {

// Only a hang reaches this: every wait in these tests is for an event that must come.
inline constexpr int kReadDeadlineSeconds = 20;

// Collects every log line; tests read it after the event that follows the line.
class CapturedLog : public spdlog::sinks::base_sink<std::mutex> {
 public:
  std::vector<std::string> Lines() {
    std::lock_guard lock(mutex_);
    return lines_;
  }
  bool Contains(const std::string& a, const std::string& b = "", const std::string& c = "") {
    for (const auto& line : Lines()) {
      if (line.find(a) != std::string::npos && line.find(b) != std::string::npos && line.find(c) != std::string::npos) {
        return true;
      }
    }
    return false;
  }
  // Waits until a line containing `text` is logged (bounded only against a hang).
  bool WaitFor(const std::string& text) {
    std::unique_lock lock(mutex_);
    return logged_.wait_for(lock, std::chrono::seconds(kReadDeadlineSeconds), [&] {
      for (const auto& line : lines_) {
        if (line.find(text) != std::string::npos) return true;
      }
      return false;
    });
  }
  std::string Dump() {
    std::string all;
    for (const auto& line : Lines()) all.append(line).append("\n");
    return all;
  }

 protected:
  void sink_it_(const spdlog::details::log_msg& msg) override {
    lines_.emplace_back(msg.payload.data(), msg.payload.size());
    logged_.notify_all();
  }
  void flush_() override {}

 private:
  std::vector<std::string> lines_;
  std::condition_variable_any logged_;
};

// Installs a CapturedLog as the default logger for one test.
class LogCapture {
 public:
  LogCapture() : sink_(std::make_shared<CapturedLog>()) {
    previous_ = spdlog::default_logger();
    auto logger = std::make_shared<spdlog::logger>("test", sink_);
    logger->set_level(spdlog::level::debug);
    spdlog::set_default_logger(logger);
  }
  ~LogCapture() { spdlog::set_default_logger(previous_); }
  CapturedLog& log() { return *sink_; }

 private:
  std::shared_ptr<CapturedLog> sink_;
  std::shared_ptr<spdlog::logger> previous_;
};

// A CoreServer on port 0 with Run() on a thread; the destructor stops it and waits for Run().
class ServerThread {
 public:
  explicit ServerThread(ServerOptions options = {}) : server_(WithEphemeralPort(std::move(options))) {
    finished_ = std::async(std::launch::async, [this] { server_.Run(); });
  }
  ~ServerThread() {
    server_.Stop();
    finished_.wait();
  }
  std::uint16_t port() const { return server_.bound_port(); }
  CoreServer& server() { return server_; }
  // Waits for Run() to return on its own (e.g. after --sessions N).
  bool WaitUntilFinished() {
    return finished_.wait_for(std::chrono::seconds(kReadDeadlineSeconds)) == std::future_status::ready;
  }

 private:
  static ServerOptions WithEphemeralPort(ServerOptions options) {
    options.port = 0;
    return options;
  }
  CoreServer server_;
  std::future<void> finished_;
};

struct Received {
  enum class Kind { kFrame, kEof, kError } kind = Kind::kError;
  std::int32_t code = 0;
  std::vector<std::uint8_t> payload;
  std::string detail;
  wire::Frame frame() const { return wire::Frame{.code = code, .payload = payload, .offset = 0}; }
};

// One blocking client connection that speaks typed RL-Glue messages.
class Peer {
 public:
  // Connects to the server; sends the handshake unless `role` is empty.
  Peer(std::uint16_t port, std::optional<wire::Role> role, const std::string& handshake_payload = "") {
    fd_ = ::socket(AF_INET, SOCK_STREAM, 0);
    if (fd_ < 0) throw std::runtime_error(std::string("socket: ") + std::strerror(errno));
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_port = htons(port);
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    if (::connect(fd_, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0) {
      throw std::runtime_error(std::string("connect: ") + std::strerror(errno));
    }
    timeval deadline{.tv_sec = kReadDeadlineSeconds, .tv_usec = 0};
    ::setsockopt(fd_, SOL_SOCKET, SO_RCVTIMEO, &deadline, sizeof deadline);
    int one = 1;
    ::setsockopt(fd_, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
    if (role) Send(wire::Connect{wire::ToInt(wire::ConnectionCode(*role)), handshake_payload});
  }
  ~Peer() { Close(); }
  Peer(const Peer&) = delete;
  Peer& operator=(const Peer&) = delete;

  template <class Message>
  bool Send(const Message& message) {
    return SendBytes(encoder_.Encode(message));
  }
  bool SendBytes(std::span<const std::uint8_t> bytes) {
    return ::send(fd_, bytes.data(), bytes.size(), MSG_NOSIGNAL) == static_cast<ssize_t>(bytes.size());
  }

  Received Read() {
    Received result;
    while (true) {
      if (auto frame = decoder_.Next()) {
        result.kind = Received::Kind::kFrame;
        result.code = frame->code;
        result.payload.assign(frame->payload.begin(), frame->payload.end());
        return result;
      }
      std::uint8_t buffer[4096];
      const ssize_t n = ::recv(fd_, buffer, sizeof buffer, 0);
      if (n == 0) {
        result.kind = decoder_.buffered() == 0 ? Received::Kind::kEof : Received::Kind::kError;
        result.detail = "end of stream";
        return result;
      }
      if (n < 0) {
        result.detail = errno == EAGAIN ? "no frame within the test deadline" : std::strerror(errno);
        return result;
      }
      decoder_.Feed({buffer, static_cast<std::size_t>(n)});
    }
  }

  // The next frame parsed as a message of `Stream`; throws (failing the test) otherwise.
  template <class Stream>
  Stream Expect() {
    const Received received = Read();
    if (received.kind != Received::Kind::kFrame) throw std::runtime_error("expected a frame, got: " + received.detail);
    Stream message;
    if (auto error = wire::Parse(received.frame(), wire::Limits{}, message)) {
      throw std::runtime_error("frame does not parse: " + error->Describe());
    }
    return message;
  }

  // True when the next thing this connection sees is the server closing it (EOF or reset).
  bool ClosedByServer() {
    const Received received = Read();
    return received.kind == Received::Kind::kEof ||
           (received.kind == Received::Kind::kError && received.detail != "no frame within the test deadline");
  }
  // True when the server sends kRLTerm and then closes.
  bool TermThenClose() {
    const Received received = Read();
    return received.kind == Received::Kind::kFrame && received.code == wire::ToInt(wire::Code::kRLTerm) &&
           received.payload.empty() && ClosedByServer();
  }

  // From now on the kernel stamps each arriving segment (SO_TIMESTAMPNS), so the order in which two
  // connections received their bytes can be compared, whichever reader thread wakes first.
  void StampArrivals() {
    int one = 1;
    ::setsockopt(fd_, SOL_SOCKET, SO_TIMESTAMPNS, &one, sizeof one);
  }
  // Reads what the server sends next (nothing may be buffered yet) and returns the kernel's arrival
  // time of it in nanoseconds, or -1 if nothing came or it carried no stamp; `code` gets its
  // frame's code.
  std::int64_t NextArrivalNanoseconds(std::int32_t& code) {
    std::uint8_t buffer[64];
    alignas(cmsghdr) char control[CMSG_SPACE(sizeof(timespec))];
    iovec vector{.iov_base = buffer, .iov_len = sizeof buffer};
    msghdr message{};
    message.msg_iov = &vector;
    message.msg_iovlen = 1;
    message.msg_control = control;
    message.msg_controllen = sizeof control;
    const ssize_t n = ::recvmsg(fd_, &message, 0);
    if (n <= 0) return -1;
    decoder_.Feed({buffer, static_cast<std::size_t>(n)});
    const auto frame = decoder_.Next();
    code = frame ? frame->code : -1;
    for (cmsghdr* header = CMSG_FIRSTHDR(&message); header; header = CMSG_NXTHDR(&message, header)) {
      if (header->cmsg_level == SOL_SOCKET && header->cmsg_type == SCM_TIMESTAMPNS) {
        timespec stamp;
        std::memcpy(&stamp, CMSG_DATA(header), sizeof stamp);
        return std::int64_t{stamp.tv_sec} * 1'000'000'000 + stamp.tv_nsec;
      }
    }
    return -1;
  }

  // "127.0.0.1:<our port>", as the server's log lines name this peer.
  std::string address() const {
    sockaddr_in local{};
    socklen_t size = sizeof local;
    ::getsockname(fd_, reinterpret_cast<sockaddr*>(&local), &size);
    return "127.0.0.1:" + std::to_string(ntohs(local.sin_port));
  }

  void Close() {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
  }

 private:
  int fd_ = -1;
  wire::Encoder encoder_;
  wire::FrameDecoder decoder_;
};

inline wire::AbstractType Ints(std::vector<std::int32_t> ints) {
  return wire::AbstractType{.ints = std::move(ints), .doubles = {}, .chars = {}};
}

}  // namespace rlbridge::net::testing
