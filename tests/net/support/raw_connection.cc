#include "tests/net/support/raw_connection.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "codec/wire/byte_order.h"
#include "codec/wire/codes.h"

namespace rlbridge::testing {

using Clock = std::chrono::steady_clock;

std::int32_t ReadResult::code() const {
  return frame.size() >= 4 ? static_cast<std::int32_t>(wire::detail::LoadBe32(frame.data())) : 0;
}

std::string ReadResult::Describe() const {
  switch (kind) {
    case Kind::kFrame:
      return "frame " + wire::DescribeCode(code()) + " len " + std::to_string(frame.size() - 8) +
             (frame.size() <= 72 ? " [" + Hex(frame) + "]" : "");
    case Kind::kEof: return "EOF" + (detail.empty() ? "" : " (" + detail + ")");
    case Kind::kReset: return "connection reset (" + detail + ")";
    case Kind::kDeadline: return "nothing within the deadline (" + detail + ")";
    case Kind::kError: return "error (" + detail + ")";
  }
  return "?";
}

RawConnection::RawConnection(std::uint16_t port) : RawConnection(port, "") {}

RawConnection::RawConnection(std::uint16_t port, const std::string& source_address) {
  fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd_ < 0) throw std::runtime_error(std::string("socket: ") + std::strerror(errno));
  if (!source_address.empty()) {
    sockaddr_in source{};
    source.sin_family = AF_INET;
    source.sin_port = 0;
    if (::inet_pton(AF_INET, source_address.c_str(), &source.sin_addr) != 1 ||
        ::bind(fd_, reinterpret_cast<const sockaddr*>(&source), sizeof source) != 0) {
      const std::string reason = std::strerror(errno);
      ::close(fd_);
      fd_ = -1;
      throw std::runtime_error("bind to source " + source_address + ": " + reason);
    }
  }
  const int one = 1;
  ::setsockopt(fd_, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(port);
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::connect(fd_, reinterpret_cast<const sockaddr*>(&address), sizeof address) != 0) {
    const std::string reason = std::strerror(errno);
    ::close(fd_);
    fd_ = -1;
    throw std::runtime_error("connect to 127.0.0.1:" + std::to_string(port) + ": " + reason);
  }
}

RawConnection::~RawConnection() { Close(); }

RawConnection::RawConnection(RawConnection&& other) noexcept
    : fd_(other.fd_), pending_(std::move(other.pending_)), last_error_(std::move(other.last_error_)) {
  other.fd_ = -1;
}

bool RawConnection::Send(std::span<const std::uint8_t> bytes) {
  while (!bytes.empty()) {
    const ssize_t n = ::send(fd_, bytes.data(), bytes.size(), MSG_NOSIGNAL);
    if (n < 0) {
      if (errno == EINTR) continue;
      last_error_ = std::strerror(errno);
      return false;
    }
    bytes = bytes.subspan(static_cast<std::size_t>(n));
  }
  return true;
}

ReadResult RawConnection::ReadFrame(std::chrono::milliseconds deadline) {
  const auto give_up_at = Clock::now() + deadline;
  for (;;) {
    if (pending_.size() >= 8) {
      const std::size_t frame_bytes = 8 + std::size_t{wire::detail::LoadBe32(pending_.data() + 4)};
      if (pending_.size() >= frame_bytes) {
        ReadResult result{.kind = ReadResult::Kind::kFrame, .frame = Bytes(pending_.begin(), pending_.begin() + static_cast<std::ptrdiff_t>(frame_bytes)), .detail = {}};
        pending_.erase(pending_.begin(), pending_.begin() + static_cast<std::ptrdiff_t>(frame_bytes));
        return result;
      }
    }
    const std::string partial = pending_.empty() ? "" : std::to_string(pending_.size()) + " bytes of a frame pending";
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(give_up_at - Clock::now());
    if (left.count() <= 0) return {.kind = ReadResult::Kind::kDeadline, .frame = {}, .detail = partial};
    pollfd descriptor{.fd = fd_, .events = POLLIN, .revents = 0};
    const int ready = ::poll(&descriptor, 1, static_cast<int>(left.count()));
    if (ready < 0 && errno != EINTR) return {.kind = ReadResult::Kind::kError, .frame = {}, .detail = std::strerror(errno)};
    if (ready <= 0) continue;
    std::uint8_t chunk[65536];
    const ssize_t n = ::recv(fd_, chunk, sizeof chunk, 0);
    if (n == 0) return {.kind = ReadResult::Kind::kEof, .frame = {}, .detail = partial};
    if (n < 0) {
      if (errno == EINTR) continue;
      const auto kind = errno == ECONNRESET ? ReadResult::Kind::kReset : ReadResult::Kind::kError;
      return {.kind = kind, .frame = {}, .detail = std::strerror(errno)};
    }
    pending_.insert(pending_.end(), chunk, chunk + n);
  }
}

bool RawConnection::WaitForClose(std::vector<Bytes>* frames_before, std::chrono::milliseconds deadline) {
  const auto give_up_at = Clock::now() + deadline;
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(give_up_at - Clock::now());
    ReadResult result = ReadFrame(std::max(left, std::chrono::milliseconds(0)));
    switch (result.kind) {
      case ReadResult::Kind::kFrame:
        if (frames_before) frames_before->push_back(std::move(result.frame));
        continue;
      case ReadResult::Kind::kEof:
      case ReadResult::Kind::kReset: return true;
      default: return false;
    }
  }
}

void RawConnection::ShutdownWrite() {
  if (fd_ >= 0) ::shutdown(fd_, SHUT_WR);
}

void RawConnection::Close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

Bytes Frame(std::int32_t code, std::span<const std::uint8_t> payload) {
  Bytes frame = HeaderOnly(code, static_cast<std::uint32_t>(payload.size()));
  frame.insert(frame.end(), payload.begin(), payload.end());
  return frame;
}

Bytes HeaderOnly(std::int32_t code, std::uint32_t payload_len) {
  Bytes header(8);
  wire::detail::StoreBe32(header.data(), static_cast<std::uint32_t>(code));
  wire::detail::StoreBe32(header.data() + 4, payload_len);
  return header;
}

std::string Hex(std::span<const std::uint8_t> bytes) {
  static constexpr char kDigits[] = "0123456789abcdef";
  std::string text;
  text.reserve(bytes.size() * 2);
  for (std::uint8_t b : bytes) {
    text.push_back(kDigits[b >> 4]);
    text.push_back(kDigits[b & 15]);
  }
  return text;
}

}  // namespace rlbridge::testing
