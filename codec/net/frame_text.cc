#include "codec/net/frame_text.h"

#include <cstdio>

#include "codec/wire/format.h"
#include "codec/wire/frame_decoder.h"
#include "codec/wire/stream.h"

namespace rlbridge::net {

std::string_view DirectionName(Direction direction) {
  return direction == Direction::kClientToCore ? "client->core" : "core->client";
}

std::string TranscriptCodeName(bool handshake, std::int32_t code) {
  if (handshake) {
    if (wire::RoleFromConnectionCode(code)) return std::string(*wire::CodeName(code));
    return "UNKNOWN_CONNECTION_TYPE";
  }
  if (auto name = wire::CodeName(code)) return std::string(*name);
  return "UNKNOWN";
}

std::string DecodePayloadText(wire::Role role, Direction direction, bool handshake, std::int32_t code,
                              std::span<const std::uint8_t> payload, const wire::Limits& limits) {
  const wire::Frame frame{.code = code, .payload = payload, .offset = 0};
  const wire::Stream stream =
      handshake ? wire::Stream::kConnect : wire::StreamOf(role, direction == Direction::kClientToCore);
  wire::AnyMessage message;
  if (auto error = wire::Parse(stream, frame, limits, message)) {
    if (error->kind == wire::ErrorKind::kUnknownCode || error->kind == wire::ErrorKind::kUnexpectedCode) {
      return "unparsed(" + std::to_string(frame.payload.size()) + " bytes)";
    }
    return "undecodable(" + std::string(wire::ErrorKindName(error->kind)) + ": " + error->field + ")";
  }
  return wire::ToString(message);
}

std::string HexBytes(std::span<const std::uint8_t> bytes) {
  static constexpr char kDigits[] = "0123456789abcdef";
  std::string out;
  out.reserve(bytes.size() * 2);
  for (std::uint8_t b : bytes) {
    out.push_back(kDigits[b >> 4]);
    out.push_back(kDigits[b & 0xf]);
  }
  return out;
}

}  // namespace rlbridge::net
