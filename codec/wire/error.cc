#include "codec/wire/error.h"

#include "codec/wire/codes.h"

namespace rlbridge::wire {

std::string_view ErrorKindName(ErrorKind kind) {
  switch (kind) {
    case ErrorKind::kFrameTooLarge: return "frame too large";
    case ErrorKind::kUnknownCode: return "unknown code";
    case ErrorKind::kUnexpectedCode: return "unexpected code";
    case ErrorKind::kUnknownConnectionType: return "unknown connection type";
    case ErrorKind::kPayloadTooShort: return "payload too short";
    case ErrorKind::kTrailingBytes: return "trailing bytes";
    case ErrorKind::kCountOverLimit: return "count over limit";
    case ErrorKind::kStringTooLong: return "string too long";
    case ErrorKind::kTruncatedStream: return "truncated stream";
  }
  return "invalid error kind";
}

std::string Error::Describe() const {
  std::string line;
  if (kind == ErrorKind::kUnknownConnectionType) {
    // A handshake's code is a connection type; naming it as a message code would mislead.
    line = "connection type " + std::to_string(code);
  } else if (kind == ErrorKind::kTruncatedStream && code == 0) {
    line = "frame header";  // the stream ended inside the 8-byte header: there is no code
  } else {
    line = DescribeCode(code);
  }
  line.append(": ").append(field.empty() ? "frame" : field);
  line.append(" at byte ").append(std::to_string(offset));
  if (!detail.empty()) line.append(": ").append(detail);
  line.append(" (").append(ErrorKindName(kind)).append(")");
  return line;
}

}  // namespace rlbridge::wire
