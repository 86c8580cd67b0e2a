#include "codec/wire/encoder.h"

#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>

#include "codec/wire/byte_order.h"
#include "codec/wire/layout.h"

namespace rlbridge::wire {
namespace {

void CheckCount(std::size_t count, std::string_view what) {
  if (count > std::numeric_limits<std::uint32_t>::max()) {
    throw std::length_error("rlbridge::wire::Encoder: " + std::string(what) + " of " + std::to_string(count) +
                            " does not fit RL-Glue's 32-bit length field");
  }
}

// A write sink for detail::Layout that only adds up the payload size.
struct PayloadMeasure {
  std::size_t bytes = 0;
  void Int32(std::string_view, std::int32_t) { bytes += 4; }
  void UInt32(std::string_view, std::uint32_t) { bytes += 4; }
  void Double(std::string_view, double) { bytes += 8; }
  void String(std::string_view, std::string_view text) {
    CheckCount(text.size(), "string length");
    bytes += 4 + text.size();
  }
  void Abstract(std::string_view, AbstractTypeView value) {
    CheckCount(value.ints.size(), "numInts");
    CheckCount(value.doubles.size(), "numDoubles");
    CheckCount(value.chars.size(), "numChars");
    bytes += value.WireSize();
  }
  void Raw(std::string_view, std::string_view bytes_in) { bytes += bytes_in.size(); }
};

// A write sink for detail::Layout that stores each field big-endian at `out`, which
// PayloadMeasure sized exactly.
struct PayloadWriter {
  std::uint8_t* out;

  void Int32(std::string_view, std::int32_t v) { UInt32({}, static_cast<std::uint32_t>(v)); }
  void UInt32(std::string_view, std::uint32_t v) {
    detail::StoreBe32(out, v);
    out += 4;
  }
  void Double(std::string_view, double v) {
    detail::StoreBeDouble(out, v);
    out += 8;
  }
  void String(std::string_view, std::string_view text) {
    UInt32({}, static_cast<std::uint32_t>(text.size()));
    Raw({}, text);
  }
  void Abstract(std::string_view, AbstractTypeView value) {
    UInt32({}, static_cast<std::uint32_t>(value.ints.size()));
    UInt32({}, static_cast<std::uint32_t>(value.doubles.size()));
    UInt32({}, static_cast<std::uint32_t>(value.chars.size()));
    for (std::size_t i = 0; i < value.ints.size(); ++i) {
      detail::StoreBe32(out + 4 * i, static_cast<std::uint32_t>(value.ints[i]));
    }
    out += 4 * value.ints.size();
    for (std::size_t i = 0; i < value.doubles.size(); ++i) detail::StoreBeDouble(out + 8 * i, value.doubles[i]);
    out += 8 * value.doubles.size();
    Raw({}, value.chars);
  }
  void Raw(std::string_view, std::string_view bytes) {
    if (!bytes.empty()) std::memcpy(out, bytes.data(), bytes.size());
    out += bytes.size();
  }
};

}  // namespace

std::uint8_t* Encoder::StartFrame(std::int32_t code, std::size_t payload_bytes) {
  CheckCount(payload_bytes, "payload_len");
  // resize only grows: the buffer is sized for the largest frame so far and never shrinks.
  if (buffer_.size() < 8 + payload_bytes) buffer_.resize(8 + payload_bytes);
  detail::StoreBe32(buffer_.data(), static_cast<std::uint32_t>(code));
  detail::StoreBe32(buffer_.data() + 4, static_cast<std::uint32_t>(payload_bytes));
  return buffer_.data() + 8;
}

template <class M>
  requires requires { M::kCode; }
std::span<const std::uint8_t> Encoder::Encode(const M& m) {
  PayloadMeasure measure;
  detail::Layout(measure, m);
  PayloadWriter writer{StartFrame(ToInt(M::kCode), measure.bytes)};
  detail::Layout(writer, m);
  return Written(measure.bytes);
}

std::span<const std::uint8_t> Encoder::Encode(const Connect& m) {
  PayloadWriter writer{StartFrame(m.connection_type, m.payload.size())};
  detail::Layout(writer, m);
  return Written(m.payload.size());
}

std::span<const std::uint8_t> Encoder::Encode(const AgentRequest& m) {
  return std::visit([this](const auto& alternative) { return Encode(alternative); }, m);
}
std::span<const std::uint8_t> Encoder::Encode(const AgentReply& m) {
  return std::visit([this](const auto& alternative) { return Encode(alternative); }, m);
}
std::span<const std::uint8_t> Encoder::Encode(const EnvRequest& m) {
  return std::visit([this](const auto& alternative) { return Encode(alternative); }, m);
}
std::span<const std::uint8_t> Encoder::Encode(const EnvReply& m) {
  return std::visit([this](const auto& alternative) { return Encode(alternative); }, m);
}
std::span<const std::uint8_t> Encoder::Encode(const ExperimentRequest& m) {
  return std::visit([this](const auto& alternative) { return Encode(alternative); }, m);
}
std::span<const std::uint8_t> Encoder::Encode(const ExperimentReply& m) {
  return std::visit([this](const auto& alternative) { return Encode(alternative); }, m);
}

std::span<const std::uint8_t> Encoder::EncodeAbstractType(Code code, AbstractTypeView value) {
  PayloadMeasure measure;
  measure.Abstract({}, value);
  PayloadWriter writer{StartFrame(ToInt(code), measure.bytes)};
  writer.Abstract({}, value);
  return Written(measure.bytes);
}

std::span<const std::uint8_t> Encoder::EncodeRewardAbstractType(Code code, double reward, AbstractTypeView value) {
  PayloadMeasure measure;
  measure.Double({}, reward);
  measure.Abstract({}, value);
  PayloadWriter writer{StartFrame(ToInt(code), measure.bytes)};
  writer.Double({}, reward);
  writer.Abstract({}, value);
  return Written(measure.bytes);
}

std::span<const std::uint8_t> Encoder::EncodeStepResult(Code code, std::int32_t terminal, double reward,
                                                        AbstractTypeView observation) {
  PayloadMeasure measure;
  measure.Int32({}, terminal);
  measure.Double({}, reward);
  measure.Abstract({}, observation);
  PayloadWriter writer{StartFrame(ToInt(code), measure.bytes)};
  writer.Int32({}, terminal);
  writer.Double({}, reward);
  writer.Abstract({}, observation);
  return Written(measure.bytes);
}

std::span<const std::uint8_t> Encoder::EncodeString(Code code, std::string_view text) {
  PayloadMeasure measure;
  measure.String({}, text);
  PayloadWriter writer{StartFrame(ToInt(code), measure.bytes)};
  writer.String({}, text);
  return Written(measure.bytes);
}

std::span<const std::uint8_t> Encoder::EncodeEmpty(Code code) {
  StartFrame(ToInt(code), 0);
  return Written(0);
}

// The single-message form is a template declared in the header; every message struct gets its
// instantiation here, where the layouts are.
#define RLBRIDGE_WIRE_ENCODE(Type) template std::span<const std::uint8_t> Encoder::Encode<Type>(const Type&);
RLBRIDGE_WIRE_ENCODE(Term)
RLBRIDGE_WIRE_ENCODE(TermDone)
RLBRIDGE_WIRE_ENCODE(AgentInit)
RLBRIDGE_WIRE_ENCODE(AgentStart)
RLBRIDGE_WIRE_ENCODE(AgentStep)
RLBRIDGE_WIRE_ENCODE(AgentEnd)
RLBRIDGE_WIRE_ENCODE(AgentCleanup)
RLBRIDGE_WIRE_ENCODE(AgentMessage)
RLBRIDGE_WIRE_ENCODE(AgentInitDone)
RLBRIDGE_WIRE_ENCODE(AgentStartAction)
RLBRIDGE_WIRE_ENCODE(AgentStepAction)
RLBRIDGE_WIRE_ENCODE(AgentEndDone)
RLBRIDGE_WIRE_ENCODE(AgentCleanupDone)
RLBRIDGE_WIRE_ENCODE(AgentMessageReply)
RLBRIDGE_WIRE_ENCODE(EnvInit)
RLBRIDGE_WIRE_ENCODE(EnvStart)
RLBRIDGE_WIRE_ENCODE(EnvStep)
RLBRIDGE_WIRE_ENCODE(EnvCleanup)
RLBRIDGE_WIRE_ENCODE(EnvMessage)
RLBRIDGE_WIRE_ENCODE(EnvInitTaskSpec)
RLBRIDGE_WIRE_ENCODE(EnvStartObservation)
RLBRIDGE_WIRE_ENCODE(EnvStepResult)
RLBRIDGE_WIRE_ENCODE(EnvCleanupDone)
RLBRIDGE_WIRE_ENCODE(EnvMessageReply)
RLBRIDGE_WIRE_ENCODE(RLInit)
RLBRIDGE_WIRE_ENCODE(RLStart)
RLBRIDGE_WIRE_ENCODE(RLStep)
RLBRIDGE_WIRE_ENCODE(RLCleanup)
RLBRIDGE_WIRE_ENCODE(RLReturn)
RLBRIDGE_WIRE_ENCODE(RLNumSteps)
RLBRIDGE_WIRE_ENCODE(RLNumEpisodes)
RLBRIDGE_WIRE_ENCODE(RLEpisode)
RLBRIDGE_WIRE_ENCODE(RLAgentMessage)
RLBRIDGE_WIRE_ENCODE(RLEnvMessage)
RLBRIDGE_WIRE_ENCODE(RLTerm)
RLBRIDGE_WIRE_ENCODE(RLEnvStart)
RLBRIDGE_WIRE_ENCODE(RLEnvStep)
RLBRIDGE_WIRE_ENCODE(RLAgentStart)
RLBRIDGE_WIRE_ENCODE(RLAgentStep)
RLBRIDGE_WIRE_ENCODE(RLAgentEnd)
RLBRIDGE_WIRE_ENCODE(RLInitReply)
RLBRIDGE_WIRE_ENCODE(RLStartReply)
RLBRIDGE_WIRE_ENCODE(RLStepReply)
RLBRIDGE_WIRE_ENCODE(RLCleanupReply)
RLBRIDGE_WIRE_ENCODE(RLReturnReply)
RLBRIDGE_WIRE_ENCODE(RLNumStepsReply)
RLBRIDGE_WIRE_ENCODE(RLNumEpisodesReply)
RLBRIDGE_WIRE_ENCODE(RLEpisodeReply)
RLBRIDGE_WIRE_ENCODE(RLAgentMessageReply)
RLBRIDGE_WIRE_ENCODE(RLEnvMessageReply)
RLBRIDGE_WIRE_ENCODE(RLTermReply)
RLBRIDGE_WIRE_ENCODE(RLEnvStartReply)
RLBRIDGE_WIRE_ENCODE(RLEnvStepReply)
RLBRIDGE_WIRE_ENCODE(RLAgentStartReply)
RLBRIDGE_WIRE_ENCODE(RLAgentStepReply)
RLBRIDGE_WIRE_ENCODE(RLAgentEndReply)
#undef RLBRIDGE_WIRE_ENCODE

}  // namespace rlbridge::wire
