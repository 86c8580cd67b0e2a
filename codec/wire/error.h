// Typed decoding errors: what was wrong, in which field, at which byte offset of the stream.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace rlbridge::wire {

enum class ErrorKind : std::uint8_t {
  kFrameTooLarge,          // payload_len over Limits::max_frame_bytes
  kUnknownCode,            // a code RL-Glue does not define
  kUnexpectedCode,         // a defined code that this stream never carries (e.g. kEnvStep to an agent)
  kUnknownConnectionType,  // first frame of a client is not 1, 2 or 3
  kPayloadTooShort,        // the payload ends before the layout of its code does
  kTrailingBytes,          // the payload goes on after the layout of its code ends
  kCountOverLimit,         // an abstract-type count over Limits::max_count
  kStringTooLong,          // a string length over Limits::max_string_bytes
  kTruncatedStream,        // the stream ended inside a frame
};

std::string_view ErrorKindName(ErrorKind kind);

struct Error {
  ErrorKind kind;
  std::int32_t code = 0;      // the frame's code (0 if the header itself was cut)
  std::string field;          // e.g. "payload_len", "observation.numInts", "task_spec.length"
  std::uint64_t offset = 0;   // byte offset in the stream where the offending field starts
  std::string detail;         // e.g. "1000001 > limit 1000000"

  // One line for a human: "kEnvStep (13) reply: observation.numInts at byte 148: 1000001 >
  // limit 1000000 (count over limit)".
  std::string Describe() const;
  bool operator==(const Error&) const = default;
};

}  // namespace rlbridge::wire
