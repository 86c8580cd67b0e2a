// The human-readable columns of a transcript line: the code's name and the decoded message. The
// byte columns keep the format of shared/interop/traces/README.md; the decoded column is the
// codec's own notation (codec/wire/format.h, as `rlbridge decode` and the logs print it), from
// the message parsed for the stream it travelled on.
#pragma once

#include <cstdint>
#include <span>
#include <string>

#include "codec/wire/codes.h"
#include "codec/wire/limits.h"

namespace rlbridge::net {

enum class Direction : std::uint8_t { kClientToCore, kCoreToClient };

std::string_view DirectionName(Direction direction);  // "client->core" / "core->client"

// `handshake` = the client's first frame, named as a connection type.
std::string TranscriptCodeName(bool handshake, std::int32_t code);

std::string DecodePayloadText(wire::Role role, Direction direction, bool handshake, std::int32_t code,
                              std::span<const std::uint8_t> payload, const wire::Limits& limits);

std::string HexBytes(std::span<const std::uint8_t> bytes);

}  // namespace rlbridge::net
