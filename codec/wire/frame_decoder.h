// Incremental framing (sans-I/O): push any split of a byte stream in, pop complete frames out.
// Frame = be32 code | be32 payload_len | payload (PROTOCOL.md §3). payload_len is checked
// against Limits::max_frame_bytes from the header alone, before the buffer grows.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "codec/wire/error.h"
#include "codec/wire/limits.h"

namespace rlbridge::wire {

struct Frame {
  std::int32_t code = 0;
  std::span<const std::uint8_t> payload;  // valid until the next Feed / Prepare / Next call
  std::uint64_t offset = 0;               // stream offset of the frame's first header byte
};

class FrameDecoder {
 public:
  explicit FrameDecoder(Limits limits = {});

  // Copies bytes in. Any split works: one byte at a time or a megabyte.
  void Feed(std::span<const std::uint8_t> bytes);

  // Zero-copy alternative for a socket read: write up to `n` bytes into the returned span, then
  // Commit how many arrived.
  std::span<std::uint8_t> Prepare(std::size_t n);
  void Commit(std::size_t n);

  // The next complete frame, or std::nullopt when more bytes are needed or the stream failed
  // (then failed() is true and error() says why; the decoder stays failed).
  std::optional<Frame> Next();

  // The peer closed the stream: an error if it closed inside a frame.
  void FinishStream();

  bool failed() const { return error_.has_value(); }
  const Error& error() const { return *error_; }
  const Limits& limits() const { return limits_; }
  std::uint64_t bytes_consumed() const { return consumed_offset_; }
  // Bytes received but not yet returned as frames (e.g. frames sent right after a handshake).
  std::size_t buffered() const { return end_ - begin_; }

 private:
  Limits limits_;
  std::vector<std::uint8_t> buffer_;
  std::size_t begin_ = 0, end_ = 0;     // unconsumed bytes are buffer_[begin_, end_)
  std::uint64_t consumed_offset_ = 0;   // stream offset of buffer_[begin_]
  std::optional<Error> error_;
};

}  // namespace rlbridge::wire
