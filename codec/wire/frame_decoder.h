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

  // The peer closed the stream: an error if it closed inside a frame. Complete frames still
  // buffered are returned by Next() first; the error is raised once only the partial one is left.
  void FinishStream();

  bool failed() const { return error_.has_value(); }
  const Error& error() const { return *error_; }
  const Limits& limits() const { return limits_; }
  std::uint64_t bytes_consumed() const { return consumed_offset_; }
  // Bytes received but not yet returned as frames (e.g. frames sent right after a handshake).
  std::size_t buffered() const { return end_ - begin_; }
  // Bytes the buffer holds room for: what a hostile length claim would inflate (it must not).
  std::size_t buffer_capacity() const { return buffer_.capacity(); }

  static constexpr std::size_t kHeaderBytes = 8;

 private:
  // Room for `n` more bytes after end_: compacts first, grows only if that is not enough.
  void MakeRoom(std::size_t n);
  // Fails the decoder if the frame at begin_ has a complete header claiming too much.
  void CheckHeader();
  // After FinishStream: fails the decoder if what is left cannot become a frame.
  void CheckNothingLeft();

  Limits limits_;
  std::vector<std::uint8_t> buffer_;
  std::size_t begin_ = 0, end_ = 0;     // unconsumed bytes are buffer_[begin_, end_)
  std::uint64_t consumed_offset_ = 0;   // stream offset of buffer_[begin_]
  std::optional<Error> error_;
  bool finished_ = false;               // FinishStream was called: no more bytes will come
};

}  // namespace rlbridge::wire
