// A plain blocking TCP connection to the core for tests that speak bytes: send exactly what a
// trace or a misbehaving peer would, read whole frames (header included) under a bounded wait,
// and tell a clean close from a reset or a stall.
#pragma once

#include <chrono>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace rlbridge::testing {

using Bytes = std::vector<std::uint8_t>;

// Deadline for one expected event; far above any loopback latency, so only a hang reaches it.
inline constexpr std::chrono::milliseconds kEventDeadline{10'000};

// What the next read saw.
struct ReadResult {
  enum class Kind { kFrame, kEof, kReset, kDeadline, kError } kind = Kind::kError;
  Bytes frame;         // kFrame: the whole frame, 8-byte header included
  std::string detail;  // for the other kinds: what happened (partial bytes, errno text)

  std::int32_t code() const;
  std::string Describe() const;  // "frame kRLTerm (35) len 0", "EOF", "deadline (3 bytes pending)"
};

class RawConnection {
 public:
  // Connects to 127.0.0.1:port with TCP_NODELAY; throws std::runtime_error on failure.
  explicit RawConnection(std::uint16_t port);
  // The same from a chosen loopback source address (e.g. "127.0.0.2"): the socket is bound to it
  // before connect, so the core sees that source.
  RawConnection(std::uint16_t port, const std::string& source_address);
  ~RawConnection();
  RawConnection(RawConnection&& other) noexcept;
  RawConnection& operator=(RawConnection&&) = delete;
  RawConnection(const RawConnection&) = delete;

  // Sends all bytes; false (with errno text in last_error()) if the peer closed or reset.
  bool Send(std::span<const std::uint8_t> bytes);
  ReadResult ReadFrame(std::chrono::milliseconds deadline = kEventDeadline);
  // True if the core closes this connection (EOF or reset) within the deadline, frames before it
  // are collected into `frames_before` when given.
  bool WaitForClose(std::vector<Bytes>* frames_before = nullptr, std::chrono::milliseconds deadline = kEventDeadline);

  void ShutdownWrite();  // half-close: FIN to the core, our read side stays open
  void Close();
  bool open() const { return fd_ >= 0; }
  const std::string& last_error() const { return last_error_; }

 private:
  int fd_ = -1;
  Bytes pending_;  // received bytes not yet returned as a frame
  std::string last_error_;
};

// Frame builders for hand-made bytes: be32 code | be32 length | payload.
Bytes Frame(std::int32_t code, std::span<const std::uint8_t> payload = {});
Bytes HeaderOnly(std::int32_t code, std::uint32_t payload_len);
std::string Hex(std::span<const std::uint8_t> bytes);

}  // namespace rlbridge::testing
