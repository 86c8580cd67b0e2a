// The seven streams of an RL-Glue session as values, for code that handles any of them (the
// transcript decoder, the fuzzer, tests): which stream a frame is on decides how it parses.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>
#include <variant>

#include "codec/wire/encoder.h"
#include "codec/wire/error.h"
#include "codec/wire/frame_decoder.h"
#include "codec/wire/limits.h"
#include "codec/wire/messages.h"

namespace rlbridge::wire {

// Enumerators are in the order of AnyMessage's alternatives.
enum class Stream : std::uint8_t {
  kConnect,            // a client's first frame
  kAgentRequest,       // core -> agent
  kAgentReply,         // agent -> core
  kEnvRequest,         // core -> environment
  kEnvReply,           // environment -> core
  kExperimentRequest,  // experiment -> core
  kExperimentReply,    // core -> experiment
};
inline constexpr std::array kAllStreams{Stream::kConnect,    Stream::kAgentRequest,      Stream::kAgentReply,
                                        Stream::kEnvRequest, Stream::kEnvReply,          Stream::kExperimentRequest,
                                        Stream::kExperimentReply};

// "handshake", "core -> agent", "agent -> core", ...
std::string_view StreamName(Stream stream);

// The stream after the handshake: frames the client of `role` sends (from_client) or receives.
Stream StreamOf(Role role, bool from_client);

using AnyMessage = std::variant<Connect, AgentRequest, AgentReply, EnvRequest, EnvReply, ExperimentRequest, ExperimentReply>;

// Parse as a message of `stream`; `out` is switched to that stream's alternative (kept, with its
// capacity, when it already holds it).
std::optional<Error> Parse(Stream stream, const Frame& frame, const Limits& limits, AnyMessage& out);

std::span<const std::uint8_t> Encode(Encoder& encoder, const AnyMessage& message);

}  // namespace rlbridge::wire
