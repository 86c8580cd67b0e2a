// libFuzzer target for the wire codec. Input: one control byte, then a byte stream.
//   control & 0x07: chunk-size exponent for feeding the stream (0 = one byte at a time)
//   control & 0x08: feed through Prepare/Commit instead of Feed
//   control & 0x80: tiny limits, so limit errors are reachable
// Properties checked (abort on violation):
//   * split feeding yields exactly the frames (and the final error) of feeding everything at once;
//   * every frame that parses on any of the 7 streams re-encodes to its own bytes;
//   * parsing in place (a reused message) gives the same result as parsing into a fresh one.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "codec/wire/byte_order.h"
#include "codec/wire/encoder.h"
#include "codec/wire/format.h"
#include "codec/wire/frame_decoder.h"
#include "codec/wire/stream.h"

namespace {

using namespace rlbridge::wire;

[[noreturn]] void Fail(const char* what) {
  std::fprintf(stderr, "fuzz_wire_decoder: %s\n", what);
  std::abort();
}

struct FrameCopy {
  std::int32_t code;
  std::vector<std::uint8_t> payload;
  std::uint64_t offset;
  bool operator==(const FrameCopy&) const = default;
};

std::vector<std::uint8_t> FrameBytes(const Frame& frame) {
  std::vector<std::uint8_t> bytes(8 + frame.payload.size());
  detail::StoreBe32(bytes.data(), static_cast<std::uint32_t>(frame.code));
  detail::StoreBe32(bytes.data() + 4, static_cast<std::uint32_t>(frame.payload.size()));
  if (!frame.payload.empty()) std::memcpy(bytes.data() + 8, frame.payload.data(), frame.payload.size());
  return bytes;
}

// Messages kept from frame to frame, one per stream, to exercise parsing in place.
AnyMessage& Reused(Stream stream) {
  static AnyMessage reused[kAllStreams.size()];
  return reused[static_cast<std::size_t>(stream)];
}

void CheckFrame(const Frame& frame, const Limits& limits, Encoder& encoder) {
  const std::vector<std::uint8_t> bytes = FrameBytes(frame);
  bool formatted = false;  // formatting once per frame is enough to exercise it, and it is slow
  for (Stream stream : kAllStreams) {
    AnyMessage fresh;
    const auto error = Parse(stream, frame, limits, fresh);
    AnyMessage& reused = Reused(stream);
    const auto reused_error = Parse(stream, frame, limits, reused);
    if (error != reused_error) Fail("parsing in place gave a different error than parsing fresh");
    const bool filled = !error || error->kind == ErrorKind::kUnknownConnectionType;
    if (!filled) continue;
    const auto encoded = Encode(encoder, fresh);
    if (encoded.size() != bytes.size() || !std::equal(encoded.begin(), encoded.end(), bytes.begin())) {
      Fail("a parsed frame did not re-encode to its own bytes");
    }
    const auto encoded_reused = Encode(encoder, reused);
    if (encoded_reused.size() != bytes.size() || !std::equal(encoded_reused.begin(), encoded_reused.end(), bytes.begin())) {
      Fail("a frame parsed in place did not re-encode to its own bytes");
    }
    if (!formatted && ToString(fresh, FormatOptions{.max_items = 4, .max_text = 16}).empty()) Fail("empty message text");
    formatted = true;
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::uint8_t control = data[0];
  const std::span<const std::uint8_t> stream(data + 1, size - 1);
  const Limits limits = (control & 0x80) ? Limits{.max_frame_bytes = 64, .max_count = 8, .max_string_bytes = 16} : Limits{};

  // Reference: everything at once.
  FrameDecoder whole(limits);
  whole.Feed(stream);
  whole.FinishStream();
  std::vector<FrameCopy> expected;
  while (auto frame = whole.Next()) {
    expected.push_back({frame->code, {frame->payload.begin(), frame->payload.end()}, frame->offset});
  }

  // The same stream in chunks of 1 .. 2^k bytes, varying with position.
  FrameDecoder split(limits);
  Encoder encoder;
  std::size_t index = 0;
  const std::size_t max_chunk = std::size_t{1} << (control & 0x07);
  std::uint32_t lcg = control * 2654435761u + 1;
  auto drain = [&] {
    while (auto frame = split.Next()) {
      if (index >= expected.size()) Fail("split feeding produced an extra frame");
      const FrameCopy& want = expected[index++];
      if (frame->code != want.code || frame->offset != want.offset || frame->payload.size() != want.payload.size() ||
          !std::equal(frame->payload.begin(), frame->payload.end(), want.payload.begin())) {
        Fail("split feeding produced a different frame");
      }
      CheckFrame(*frame, limits, encoder);
    }
  };
  for (std::size_t pos = 0; pos < stream.size();) {
    lcg = lcg * 1664525u + 1013904223u;
    const std::size_t n = std::min(stream.size() - pos, 1 + (lcg >> 8) % max_chunk);
    if (control & 0x08) {
      auto room = split.Prepare(n);
      std::memcpy(room.data(), stream.data() + pos, n);
      split.Commit(n);
    } else {
      split.Feed(stream.subspan(pos, n));
    }
    pos += n;
    drain();
  }
  split.FinishStream();
  drain();
  if (index != expected.size()) Fail("split feeding produced fewer frames");
  if (split.failed() != whole.failed()) Fail("split and whole feeding disagree on failure");
  if (split.failed() && !(split.error() == whole.error())) Fail("split and whole feeding report different errors");
  if (split.failed() && split.error().Describe().empty()) Fail("empty error description");
  return 0;
}
