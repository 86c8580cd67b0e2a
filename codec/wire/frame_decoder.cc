#include "codec/wire/frame_decoder.h"

#include <algorithm>
#include <cstring>
#include <string>

#include "codec/wire/byte_order.h"

namespace rlbridge::wire {
namespace {

// Smallest buffer worth allocating: a few typical frames, far below any limit.
constexpr std::size_t kMinBufferBytes = 512;

}  // namespace

FrameDecoder::FrameDecoder(Limits limits) : limits_(limits) {}

void FrameDecoder::MakeRoom(std::size_t n) {
  if (begin_ == end_) begin_ = end_ = 0;  // everything consumed: start over at the front for free
  if (buffer_.size() - end_ >= n) return;
  if (begin_ > 0) {  // shift the unconsumed tail to the front before considering growth
    std::memmove(buffer_.data(), buffer_.data() + begin_, end_ - begin_);
    end_ -= begin_;
    begin_ = 0;
    if (buffer_.size() - end_ >= n) return;
  }
  // Doubling keeps a byte-at-a-time feed linear; the cap keeps doubling from overshooting the
  // largest frame we would ever accept. A single Feed larger than that still gets what it needs.
  const std::size_t needed = end_ + n;
  const std::size_t largest_frame = std::size_t{limits_.max_frame_bytes} + kHeaderBytes;
  const std::size_t doubled = std::min(buffer_.size() * 2, largest_frame);
  buffer_.resize(std::max({needed, doubled, kMinBufferBytes}));
}

void FrameDecoder::Feed(std::span<const std::uint8_t> bytes) {
  if (error_ || bytes.empty()) return;  // a failed stream stays failed; its bytes are dropped
  // Take the rest of a header on its own first, so an oversized claim is rejected before the
  // bytes after it are buffered.
  if (buffered() < kHeaderBytes) {
    const std::size_t header_part = std::min(kHeaderBytes - buffered(), bytes.size());
    MakeRoom(header_part);
    std::memcpy(buffer_.data() + end_, bytes.data(), header_part);
    end_ += header_part;
    bytes = bytes.subspan(header_part);
    CheckHeader();
    if (error_ || bytes.empty()) return;
  }
  MakeRoom(bytes.size());
  std::memcpy(buffer_.data() + end_, bytes.data(), bytes.size());
  end_ += bytes.size();
}

std::span<std::uint8_t> FrameDecoder::Prepare(std::size_t n) {
  if (error_) begin_ = end_ = 0;  // whatever the caller writes is discarded by Commit
  MakeRoom(n);
  return {buffer_.data() + end_, n};
}

void FrameDecoder::Commit(std::size_t n) {
  if (error_) return;
  end_ += std::min(n, buffer_.size() - end_);
  CheckHeader();
}

void FrameDecoder::CheckHeader() {
  if (error_ || buffered() < kHeaderBytes) return;
  const std::uint32_t payload_len = detail::LoadBe32(buffer_.data() + begin_ + 4);
  if (payload_len <= limits_.max_frame_bytes) return;
  error_ = Error{.kind = ErrorKind::kFrameTooLarge,
                 .code = static_cast<std::int32_t>(detail::LoadBe32(buffer_.data() + begin_)),
                 .field = "payload_len",
                 .offset = consumed_offset_ + 4,
                 .detail = std::to_string(payload_len) + " > limit " + std::to_string(limits_.max_frame_bytes)};
}

std::optional<Frame> FrameDecoder::Next() {
  if (error_) return std::nullopt;
  CheckHeader();
  if (error_) return std::nullopt;
  if (buffered() < kHeaderBytes) {
    CheckNothingLeft();
    return std::nullopt;
  }
  const std::uint8_t* header = buffer_.data() + begin_;
  const std::uint32_t payload_len = detail::LoadBe32(header + 4);
  const std::size_t frame_bytes = kHeaderBytes + payload_len;
  if (buffered() < frame_bytes) {
    CheckNothingLeft();
    return std::nullopt;
  }
  Frame frame{.code = static_cast<std::int32_t>(detail::LoadBe32(header)),
              .payload = {header + kHeaderBytes, payload_len},
              .offset = consumed_offset_};
  begin_ += frame_bytes;
  consumed_offset_ += frame_bytes;
  return frame;
}

void FrameDecoder::FinishStream() {
  finished_ = true;
  if (error_ || buffered() == 0) return;
  CheckHeader();
  if (error_) return;
  // A complete frame at the front is still returned by Next(); the check happens once it is gone.
  if (buffered() >= kHeaderBytes &&
      buffered() >= kHeaderBytes + detail::LoadBe32(buffer_.data() + begin_ + 4)) {
    return;
  }
  CheckNothingLeft();
}

void FrameDecoder::CheckNothingLeft() {
  if (!finished_ || error_ || buffered() == 0) return;
  if (buffered() < kHeaderBytes) {
    error_ = Error{.kind = ErrorKind::kTruncatedStream,
                   .code = 0,
                   .field = "header",
                   .offset = consumed_offset_,
                   .detail = "stream ended after " + std::to_string(buffered()) + " of the 8 header bytes"};
    return;
  }
  const std::uint8_t* header = buffer_.data() + begin_;
  error_ = Error{.kind = ErrorKind::kTruncatedStream,
                 .code = static_cast<std::int32_t>(detail::LoadBe32(header)),
                 .field = "payload",
                 .offset = consumed_offset_ + kHeaderBytes,
                 .detail = "stream ended after " + std::to_string(buffered() - kHeaderBytes) + " of " +
                           std::to_string(detail::LoadBe32(header + 4)) + " payload bytes"};
}

}  // namespace rlbridge::wire
