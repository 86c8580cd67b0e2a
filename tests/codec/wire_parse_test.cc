// Parse: bounds on counts and strings before allocation, code errors, offsets, in-place reuse.
#include <gtest/gtest.h>

#include "codec/wire/byte_order.h"
#include "codec/wire/encoder.h"
#include "codec/wire/parse.h"
#include "tests/codec/wire_test_util.h"

namespace rlbridge::wire {
namespace {

using testing::Hex;
using testing::OnlyFrame;

// Parses `bytes` (one whole frame) as a message of `Stream`; the frame sits at stream offset
// `prefix` so that offsets in errors are checked as absolute stream offsets.
template <class Stream>
std::optional<Error> ParseBytes(std::vector<std::uint8_t> bytes, Stream& out, Limits limits = {},
                                std::size_t prefix = 0) {
  std::vector<std::uint8_t> stream;
  for (std::size_t i = 0; i < prefix / 8; ++i) {
    const auto cleanup = Hex("00000008 00000000");  // any 8-byte frame will do as padding
    stream.insert(stream.end(), cleanup.begin(), cleanup.end());
  }
  stream.insert(stream.end(), bytes.begin(), bytes.end());
  FrameDecoder frames(limits);
  frames.Feed(stream);
  for (std::size_t i = 0; i < prefix / 8; ++i) frames.Next();
  auto frame = frames.Next();
  if (!frame) throw std::runtime_error("incomplete test frame");
  return Parse(*frame, limits, out);
}

// An AgentStart frame whose observation claims the given counts and really carries the arrays.
std::vector<std::uint8_t> AgentStartWithCounts(std::uint32_t ints, std::uint32_t doubles, std::uint32_t chars) {
  const std::size_t payload = 12 + 4 * std::size_t{ints} + 8 * std::size_t{doubles} + chars;
  std::vector<std::uint8_t> bytes(8 + payload, 0);
  detail::StoreBe32(bytes.data(), 5);
  detail::StoreBe32(bytes.data() + 4, static_cast<std::uint32_t>(payload));
  detail::StoreBe32(bytes.data() + 8, ints);
  detail::StoreBe32(bytes.data() + 12, doubles);
  detail::StoreBe32(bytes.data() + 16, chars);
  return bytes;
}

TEST(WireParse, CountOfExactlyOneMillionIsAccepted) {
  AgentRequest out;
  ASSERT_EQ(ParseBytes(AgentStartWithCounts(1'000'000, 0, 0), out), std::nullopt);
  EXPECT_EQ(std::get<AgentStart>(out).observation.ints.size(), 1'000'000u);
  ASSERT_EQ(ParseBytes(AgentStartWithCounts(0, 1'000'000, 1'000'000), out), std::nullopt);
  EXPECT_EQ(std::get<AgentStart>(out).observation.doubles.size(), 1'000'000u);
  EXPECT_EQ(std::get<AgentStart>(out).observation.chars.size(), 1'000'000u);
}

TEST(WireParse, CountOfOneMillionAndOneIsRejectedWithFieldAndOffset) {
  struct Case {
    std::uint32_t ints, doubles, chars;
    const char* field;
    std::uint64_t offset;  // frame at 16: header 16..23, counts at 24, 28, 32
  };
  for (const Case& c : {Case{1'000'001, 0, 0, "observation.numInts", 24}, Case{0, 1'000'001, 0, "observation.numDoubles", 28},
                        Case{0, 0, 1'000'001, "observation.numChars", 32}}) {
    AgentRequest out;
    auto error = ParseBytes(AgentStartWithCounts(c.ints, c.doubles, c.chars), out, {}, 16);
    ASSERT_TRUE(error.has_value()) << c.field;
    EXPECT_EQ(error->kind, ErrorKind::kCountOverLimit);
    EXPECT_EQ(error->code, 5);
    EXPECT_EQ(error->field, c.field);
    EXPECT_EQ(error->offset, c.offset);
    EXPECT_EQ(error->detail, "1000001 > limit 1000000");
  }
}

TEST(WireParse, CountLargerThanThePayloadIsRejectedBeforeAllocating) {
  // numInts = 1,000,000 in a 24-byte payload: within the count limit but 4 MB short.
  AgentRequest out;
  auto error = ParseBytes(Hex("00000006 00000018  0000000000000000  000F4240 00000000 00000000  00000001"), out);
  ASSERT_TRUE(error.has_value());
  EXPECT_EQ(error->kind, ErrorKind::kPayloadTooShort);
  EXPECT_EQ(error->field, "observation.ints");
  EXPECT_EQ(error->offset, 28u);
  EXPECT_EQ(std::get<AgentStep>(out).observation.ints.capacity(), 0u) << "nothing may be allocated for the claim";
}

TEST(WireParse, StringOverLimitIsRejectedAndExactlyTheLimitIsAccepted) {
  const Limits limits{.max_string_bytes = 4};
  AgentRequest out;
  ASSERT_EQ(ParseBytes(Hex("0000000A 00000008  00000004 61626364"), out, limits), std::nullopt);
  EXPECT_EQ(std::get<AgentMessage>(out).text, "abcd");

  auto error = ParseBytes(Hex("0000000A 00000009  00000005 6162636465"), out, limits, 8);
  ASSERT_TRUE(error.has_value());
  EXPECT_EQ(error->kind, ErrorKind::kStringTooLong);
  EXPECT_EQ(error->field, "text.length");
  EXPECT_EQ(error->offset, 16u);
  EXPECT_EQ(error->detail, "5 > limit 4");
}

TEST(WireParse, StringLongerThanThePayloadIsTooShort) {
  AgentReply out;
  auto error = ParseBytes(Hex("0000000A 00000006  000000FF 6162"), out);
  ASSERT_TRUE(error.has_value());
  EXPECT_EQ(error->kind, ErrorKind::kPayloadTooShort);
  EXPECT_EQ(error->field, "text");
  EXPECT_EQ(error->offset, 12u);
}

TEST(WireParse, UnknownCodeIsNamedWithItsOffset) {
  ExperimentRequest out;
  auto error = ParseBytes(Hex("00000063 00000005 0102030405"), out, {}, 8);
  ASSERT_TRUE(error.has_value());
  EXPECT_EQ(error->kind, ErrorKind::kUnknownCode);
  EXPECT_EQ(error->code, 99);
  EXPECT_EQ(error->field, "code");
  EXPECT_EQ(error->offset, 8u);
  EXPECT_EQ(error->Describe(), "99 (unknown): code at byte 8: 99 is not an RL-Glue code (unknown code)");
}

TEST(WireParse, DefinedCodeOnTheWrongStreamIsUnexpected) {
  AgentRequest out;
  auto error = ParseBytes(Hex("0000000D 0000000C 000000000000000000000000"), out);  // kEnvStep to an agent
  ASSERT_TRUE(error.has_value());
  EXPECT_EQ(error->kind, ErrorKind::kUnexpectedCode);
  EXPECT_EQ(error->code, 13);
  EXPECT_EQ(error->detail, "kEnvStep (13) is never sent on the core -> agent stream");

  ExperimentReply reply;
  auto connect_code = ParseBytes(Hex("00000001 00000000"), reply);  // a handshake is not a reply
  ASSERT_TRUE(connect_code.has_value());
  EXPECT_EQ(connect_code->kind, ErrorKind::kUnexpectedCode);
}

TEST(WireParse, UnknownConnectionTypeStillFillsTheMessage) {
  Connect out;
  auto error = ParseBytes(Hex("00000007 00000002 6869"), out);
  ASSERT_TRUE(error.has_value());
  EXPECT_EQ(error->kind, ErrorKind::kUnknownConnectionType);
  EXPECT_EQ(error->code, 7);
  EXPECT_EQ(error->offset, 0u);
  EXPECT_EQ(out, (Connect{.connection_type = 7, .payload = "hi"}));
}

TEST(WireParse, BytesAfterTheLayoutAreTrailing) {
  AgentRequest out;
  auto error = ParseBytes(Hex("00000007 00000009  3FF0000000000000 FF"), out);
  ASSERT_TRUE(error.has_value());
  EXPECT_EQ(error->kind, ErrorKind::kTrailingBytes);
  EXPECT_EQ(error->field, "payload");
  EXPECT_EQ(error->offset, 16u);

  auto term = ParseBytes(Hex("00000023 00000001 00"), out);  // kRLTerm to an agent has no payload
  ASSERT_TRUE(term.has_value());
  EXPECT_EQ(term->kind, ErrorKind::kTrailingBytes);
}

TEST(WireParse, PayloadEndingInsideAFieldIsTooShort) {
  EnvReply out;
  auto error = ParseBytes(Hex("0000000D 00000006  00000000 3FF0"), out);
  ASSERT_TRUE(error.has_value());
  EXPECT_EQ(error->kind, ErrorKind::kPayloadTooShort);
  EXPECT_EQ(error->field, "reward");
  EXPECT_EQ(error->offset, 12u);
  EXPECT_EQ(error->detail, "needs 8 bytes, 2 left");
}

TEST(WireParse, ReplyStreamsMapCode35ToTermDone) {
  AgentReply agent;
  ASSERT_EQ(ParseBytes(Hex("00000023 00000000"), agent), std::nullopt);
  EXPECT_TRUE(std::holds_alternative<TermDone>(agent));
  EnvReply env;
  ASSERT_EQ(ParseBytes(Hex("00000023 00000000"), env), std::nullopt);
  EXPECT_TRUE(std::holds_alternative<TermDone>(env));
}

TEST(WireParse, ParseInPlaceKeepsCapacity) {
  Encoder encoder;
  const auto first = testing::ToVector(
      encoder.Encode(AgentStep{.reward = 1, .observation = {.ints = {1, 2, 3}, .doubles = {1, 2}, .chars = std::string(40, 'c')}}));
  const auto second = testing::ToVector(
      encoder.Encode(AgentStep{.reward = 2, .observation = {.ints = {4, 5, 6}, .doubles = {3, 4}, .chars = std::string(40, 'd')}}));
  AgentRequest out;
  ASSERT_EQ(ParseBytes(first, out), std::nullopt);
  const AbstractType& obs = std::get<AgentStep>(out).observation;
  const auto* ints = obs.ints.data();
  const auto* doubles = obs.doubles.data();
  const auto* chars = obs.chars.data();
  ASSERT_EQ(ParseBytes(second, out), std::nullopt);
  const AbstractType& again = std::get<AgentStep>(out).observation;
  EXPECT_EQ(again.ints.data(), ints);
  EXPECT_EQ(again.doubles.data(), doubles);
  EXPECT_EQ(again.chars.data(), chars);
  EXPECT_EQ(again.ints, (std::vector<std::int32_t>{4, 5, 6}));
  EXPECT_EQ(std::get<AgentStep>(out).reward, 2.0);
}

TEST(WireParse, TypedDecoderStopsAtTheFirstParseError) {
  Decoder<EnvReply> decoder;
  decoder.Feed(Hex("0000000E 00000000  00000063 00000000  0000000E 00000000"));
  EXPECT_NE(decoder.Next(), nullptr);
  EXPECT_EQ(decoder.Next(), nullptr);
  ASSERT_TRUE(decoder.failed());
  EXPECT_EQ(decoder.error().kind, ErrorKind::kUnknownCode);
  EXPECT_EQ(decoder.error().offset, 8u);
  EXPECT_EQ(decoder.Next(), nullptr) << "errors are sticky";
}

}  // namespace
}  // namespace rlbridge::wire
