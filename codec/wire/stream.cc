#include "codec/wire/stream.h"

#include <utility>

#include "codec/wire/parse.h"

namespace rlbridge::wire {
namespace {

template <std::size_t I>
std::optional<Error> ParseAs(const Frame& frame, const Limits& limits, AnyMessage& out) {
  auto* message = std::get_if<I>(&out);
  if (message == nullptr) message = &out.emplace<I>();
  return Parse(frame, limits, *message);
}

using ParseFunction = std::optional<Error> (*)(const Frame&, const Limits&, AnyMessage&);

// One parser per alternative, indexed like Stream.
template <std::size_t... I>
constexpr std::array<ParseFunction, sizeof...(I)> MakeParsers(std::index_sequence<I...>) {
  return {&ParseAs<I>...};
}
constexpr auto kParsers = MakeParsers(std::make_index_sequence<std::variant_size_v<AnyMessage>>{});
static_assert(kParsers.size() == kAllStreams.size());

}  // namespace

std::string_view StreamName(Stream stream) {
  switch (stream) {
    case Stream::kConnect: return "handshake";
    case Stream::kAgentRequest: return "core -> agent";
    case Stream::kAgentReply: return "agent -> core";
    case Stream::kEnvRequest: return "core -> environment";
    case Stream::kEnvReply: return "environment -> core";
    case Stream::kExperimentRequest: return "experiment -> core";
    case Stream::kExperimentReply: return "core -> experiment";
  }
  return "invalid stream";
}

Stream StreamOf(Role role, bool from_client) {
  switch (role) {
    case Role::kAgent: return from_client ? Stream::kAgentReply : Stream::kAgentRequest;
    case Role::kEnvironment: return from_client ? Stream::kEnvReply : Stream::kEnvRequest;
    case Role::kExperiment: return from_client ? Stream::kExperimentRequest : Stream::kExperimentReply;
  }
  return Stream::kConnect;  // unreachable for a valid Role
}

std::optional<Error> Parse(Stream stream, const Frame& frame, const Limits& limits, AnyMessage& out) {
  return kParsers.at(static_cast<std::size_t>(stream))(frame, limits, out);
}

std::span<const std::uint8_t> Encode(Encoder& encoder, const AnyMessage& message) {
  return std::visit([&encoder](const auto& m) { return encoder.Encode(m); }, message);
}

}  // namespace rlbridge::wire
