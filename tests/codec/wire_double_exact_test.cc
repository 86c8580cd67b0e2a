// Doubles cross the wire bit for bit: every double field (rewards, observation and action
// elements, the return) against the IEEE-754 bits of the value, written big-endian, for values a
// float cannot hold (0.1, 1e-300, DBL_MAX, denormals) and the signed zero and NaN payloads. Both
// the hot-path forms (EncodeStepResult, EncodeRewardAbstractType, EncodeAbstractType) and the
// generic Encode, so a double narrowed to float anywhere in the encoder fails here, without
// ../shared.
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "codec/wire/encoder.h"
#include "codec/wire/parse.h"
#include "tests/codec/wire_test_util.h"

namespace rlbridge::wire {
namespace {

using testing::OnlyFrame;
using testing::ToVector;

// None of these survives a round trip through float: each loses bits, flushes to zero, overflows
// to infinity, or (the NaN) loses its payload.
std::vector<double> HardDoubles() {
  using limits = std::numeric_limits<double>;
  return {0.1,
          -0.1,
          1e-300,
          -0.0,
          limits::denorm_min(),
          -limits::denorm_min(),
          limits::min() / 3,  // a denormal with many significant bits
          limits::max(),
          1.0 + limits::epsilon(),
          std::bit_cast<double>(std::uint64_t{0x7FF8'0000'DEAD'BEEF})};  // a NaN with a payload
}

std::string Hex(std::span<const std::uint8_t> bytes) {
  static constexpr char kDigits[] = "0123456789ABCDEF";
  std::string text;
  for (const std::uint8_t byte : bytes) text += {kDigits[byte >> 4], kDigits[byte & 0xF]};
  return text;
}

// The double's IEEE-754 bits, most significant byte first (PROTOCOL.md §3: network byte order).
std::string BitsOf(double value) {
  const auto bits = std::bit_cast<std::uint64_t>(value);
  std::vector<std::uint8_t> bytes;
  for (int shift = 56; shift >= 0; shift -= 8) bytes.push_back(static_cast<std::uint8_t>(bits >> shift));
  return Hex(bytes);
}

std::string Be32(std::uint32_t value) {
  return Hex(std::vector<std::uint8_t>{static_cast<std::uint8_t>(value >> 24), static_cast<std::uint8_t>(value >> 16),
                                       static_cast<std::uint8_t>(value >> 8), static_cast<std::uint8_t>(value)});
}

// Header, then the abstract type {ints = [], doubles = [d]}: counts 0, 1, 0 and the bits of d.
std::string OneDoubleType(double d) { return Be32(0) + Be32(1) + Be32(0) + BitsOf(d); }
std::string Header(Code code, std::uint32_t payload) { return Be32(static_cast<std::uint32_t>(ToInt(code))) + Be32(payload); }

AbstractType OneDouble(double d) { return AbstractType{.ints = {}, .doubles = {d}, .chars = {}}; }

std::string Written(std::span<const std::uint8_t> frame) { return Hex(frame); }

class WireDoubleExact : public ::testing::TestWithParam<double> {};

TEST_P(WireDoubleExact, EncodeStepResultWritesTheRewardAndObservationBitForBit) {
  const double value = GetParam();
  const std::vector<double> doubles{value};
  Encoder encoder;
  EXPECT_EQ(Written(encoder.EncodeStepResult(Code::kEnvStep, 0, value, AbstractTypeView({}, doubles, {}))),
            Header(Code::kEnvStep, 32) + Be32(0) + BitsOf(value) + OneDoubleType(value));
}

TEST_P(WireDoubleExact, EncodeRewardAbstractTypeWritesTheRewardAndObservationBitForBit) {
  const double value = GetParam();
  const std::vector<double> doubles{value};
  Encoder encoder;
  EXPECT_EQ(Written(encoder.EncodeRewardAbstractType(Code::kAgentStep, value, AbstractTypeView({}, doubles, {}))),
            Header(Code::kAgentStep, 28) + BitsOf(value) + OneDoubleType(value));
}

TEST_P(WireDoubleExact, EncodeAbstractTypeWritesEveryDoubleBitForBit) {
  const double value = GetParam();
  const std::vector<double> doubles{value};
  Encoder encoder;
  EXPECT_EQ(Written(encoder.EncodeAbstractType(Code::kEnvStep, AbstractTypeView({}, doubles, {}))),
            Header(Code::kEnvStep, 20) + OneDoubleType(value));
}

TEST_P(WireDoubleExact, GenericEncodeWritesEveryDoubleFieldBitForBit) {
  const double value = GetParam();
  Encoder encoder;
  EXPECT_EQ(Written(encoder.Encode(EnvStepResult{.terminal = 1, .reward = value, .observation = OneDouble(value)})),
            Header(Code::kEnvStep, 32) + Be32(1) + BitsOf(value) + OneDoubleType(value));
  EXPECT_EQ(Written(encoder.Encode(AgentStep{.reward = value, .observation = OneDouble(value)})),
            Header(Code::kAgentStep, 28) + BitsOf(value) + OneDoubleType(value));
  EXPECT_EQ(Written(encoder.Encode(AgentEnd{.reward = value})), Header(Code::kAgentEnd, 8) + BitsOf(value));
  EXPECT_EQ(Written(encoder.Encode(AgentStartAction{.action = OneDouble(value)})),
            Header(Code::kAgentStart, 20) + OneDoubleType(value));
  EXPECT_EQ(Written(encoder.Encode(RLReturnReply{.total_reward = value})), Header(Code::kRLReturn, 8) + BitsOf(value));
  EXPECT_EQ(Written(encoder.Encode(RLStepReply{.terminal = 0, .reward = value, .observation = OneDouble(value),
                                               .action = OneDouble(value)})),
            Header(Code::kRLStep, 52) + Be32(0) + BitsOf(value) + OneDoubleType(value) + OneDoubleType(value));
  EXPECT_EQ(Written(encoder.Encode(RLAgentStep{.reward = value, .observation = OneDouble(value)})),
            Header(Code::kRLAgentStep, 28) + BitsOf(value) + OneDoubleType(value));
}

// Parse keeps the bits too: what was written comes back identical, NaN payload and sign of zero included.
TEST_P(WireDoubleExact, ParseReadsBackTheSameBits) {
  const double value = GetParam();
  Encoder encoder;
  const std::vector<std::uint8_t> bytes =
      ToVector(encoder.Encode(EnvStepResult{.terminal = 0, .reward = value, .observation = OneDouble(value)}));
  FrameDecoder frames;
  EnvReply parsed;
  ASSERT_EQ(Parse(OnlyFrame(frames, bytes), Limits{}, parsed), std::nullopt);
  const auto& result = std::get<EnvStepResult>(parsed);
  EXPECT_EQ(std::bit_cast<std::uint64_t>(result.reward), std::bit_cast<std::uint64_t>(value));
  ASSERT_EQ(result.observation.doubles.size(), 1u);
  EXPECT_EQ(std::bit_cast<std::uint64_t>(result.observation.doubles[0]), std::bit_cast<std::uint64_t>(value));
}

INSTANTIATE_TEST_SUITE_P(FloatCannotHoldThem, WireDoubleExact, ::testing::ValuesIn(HardDoubles()),
                         [](const ::testing::TestParamInfo<double>& info) {
                           return "value" + std::to_string(info.index) + "_" + BitsOf(info.param);
                         });

// Several doubles in one abstract type, each at its own place (a writer that stored all of them at
// the first slot, or in little-endian order, shows here).
TEST(WireDoubleExactMany, EveryDoubleOfAnObservationKeepsItsPlaceAndBits) {
  const std::vector<double> doubles = HardDoubles();
  std::string expected_type = Be32(0) + Be32(static_cast<std::uint32_t>(doubles.size())) + Be32(0);
  for (const double d : doubles) expected_type += BitsOf(d);
  const auto payload = static_cast<std::uint32_t>(12 + 12 + 8 * doubles.size());
  Encoder encoder;
  EXPECT_EQ(Written(encoder.EncodeStepResult(Code::kEnvStep, 0, 0.1, AbstractTypeView({}, doubles, {}))),
            Header(Code::kEnvStep, payload) + Be32(0) + BitsOf(0.1) + expected_type);
  EXPECT_EQ(Written(encoder.Encode(EnvStepResult{
                .terminal = 0, .reward = 0.1, .observation = AbstractType{.ints = {}, .doubles = doubles, .chars = {}}})),
            Header(Code::kEnvStep, payload) + Be32(0) + BitsOf(0.1) + expected_type);
}

}  // namespace
}  // namespace rlbridge::wire
