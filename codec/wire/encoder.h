// Messages to bytes: one contiguous big-endian frame per message, written into a buffer that is
// reused from message to message (no heap allocation once it has grown to the largest frame).
#pragma once

#include <cstdint>
#include <span>
#include <string_view>
#include <variant>
#include <vector>

#include "codec/wire/messages.h"

namespace rlbridge::wire {

class Encoder {
 public:
  // Each returns the whole frame (header + payload), valid until the next Encode call.
  std::span<const std::uint8_t> Encode(const Connect& m);
  std::span<const std::uint8_t> Encode(const AgentRequest& m);
  std::span<const std::uint8_t> Encode(const AgentReply& m);
  std::span<const std::uint8_t> Encode(const EnvRequest& m);
  std::span<const std::uint8_t> Encode(const EnvReply& m);
  std::span<const std::uint8_t> Encode(const ExperimentRequest& m);
  std::span<const std::uint8_t> Encode(const ExperimentReply& m);

  // Any single message struct, without building a variant first.
  template <class M>
    requires requires { M::kCode; }
  std::span<const std::uint8_t> Encode(const M& m);

  // Hot-path forms that take views, so native state and action arrays go straight to the wire.
  std::span<const std::uint8_t> EncodeAbstractType(Code code, AbstractTypeView value);        // kAgentStart, kEnvStep, ...
  std::span<const std::uint8_t> EncodeRewardAbstractType(Code code, double reward, AbstractTypeView value);  // kAgentStep, kRLAgentStep
  std::span<const std::uint8_t> EncodeStepResult(Code code, std::int32_t terminal, double reward, AbstractTypeView observation);  // env reply, kRLEnvStep reply
  std::span<const std::uint8_t> EncodeString(Code code, std::string_view text);
  std::span<const std::uint8_t> EncodeEmpty(Code code);

 private:
  // Writes the header, returns where the payload's `payload_bytes` go. Throws std::length_error
  // when the payload does not fit the 32-bit length field.
  std::uint8_t* StartFrame(std::int32_t code, std::size_t payload_bytes);
  std::span<const std::uint8_t> Written(std::size_t payload_bytes) const { return {buffer_.data(), 8 + payload_bytes}; }

  // Only ever grows, so a warm encoder reuses it; its size is the largest frame so far.
  std::vector<std::uint8_t> buffer_;
};

}  // namespace rlbridge::wire
