// FrameDecoder: framing over any split, limits from the header alone, truncation, stickiness.
#include <gtest/gtest.h>

#include <random>

#include "codec/wire/encoder.h"
#include "codec/wire/frame_decoder.h"
#include "tests/codec/wire_test_util.h"

namespace rlbridge::wire {
namespace {

using testing::Hex;
using testing::ToVector;

struct SeenFrame {
  std::int32_t code;
  std::vector<std::uint8_t> payload;
  std::uint64_t offset;
  bool operator==(const SeenFrame&) const = default;
};

std::vector<SeenFrame> Drain(FrameDecoder& decoder) {
  std::vector<SeenFrame> seen;
  while (auto frame = decoder.Next()) seen.push_back({frame->code, ToVector(frame->payload), frame->offset});
  return seen;
}

// kAgentCleanup (empty), kAgentMessage "hi", kAgentEnd 1.0: 8 + 14 + 16 bytes.
const std::vector<std::uint8_t> kThreeFrames =
    Hex("00000008 00000000  0000000A 00000006 00000002 6869  00000007 00000008 3FF0000000000000");
const std::vector<SeenFrame> kThreeFramesSeen{
    {8, {}, 0}, {10, Hex("00000002 6869"), 8}, {7, Hex("3FF0000000000000"), 22}};

TEST(FrameDecoder, WholeStreamAtOnceGivesEveryFrameWithItsOffset) {
  FrameDecoder decoder;
  decoder.Feed(kThreeFrames);
  EXPECT_EQ(Drain(decoder), kThreeFramesSeen);
  EXPECT_EQ(decoder.bytes_consumed(), kThreeFrames.size());
  EXPECT_EQ(decoder.buffered(), 0u);
  EXPECT_FALSE(decoder.failed());
}

TEST(FrameDecoder, OneByteAtATimeGivesTheSameFrames) {
  FrameDecoder decoder;
  std::vector<SeenFrame> seen;
  for (std::uint8_t byte : kThreeFrames) {
    decoder.Feed({&byte, 1});
    for (auto& frame : Drain(decoder)) seen.push_back(std::move(frame));
  }
  EXPECT_EQ(seen, kThreeFramesSeen);
  decoder.FinishStream();
  EXPECT_FALSE(decoder.failed());
}

TEST(FrameDecoder, RandomSplitsOfALargeFrameGiveTheSameFrame) {
  Encoder encoder;
  AgentStep step{.reward = 0.5, .observation = {.ints = std::vector<std::int32_t>(5000, 7), .doubles = {1.0}, .chars = "q"}};
  const auto bytes = ToVector(encoder.Encode(step));
  std::mt19937 rng(12345);
  for (int round = 0; round < 20; ++round) {
    FrameDecoder decoder;
    std::vector<SeenFrame> seen;
    std::size_t pos = 0;
    while (pos < bytes.size()) {
      const std::size_t n = std::min<std::size_t>(bytes.size() - pos, 1 + rng() % 3000);
      decoder.Feed(std::span(bytes).subspan(pos, n));
      pos += n;
      for (auto& frame : Drain(decoder)) seen.push_back(std::move(frame));
    }
    ASSERT_EQ(seen.size(), 1u);
    EXPECT_EQ(seen[0].payload, std::vector<std::uint8_t>(bytes.begin() + 8, bytes.end()));
  }
}

TEST(FrameDecoder, PrepareAndCommitDeliverLikeFeed) {
  FrameDecoder decoder;
  std::vector<SeenFrame> seen;
  for (std::size_t pos = 0; pos < kThreeFrames.size(); pos += 5) {
    const std::size_t n = std::min<std::size_t>(5, kThreeFrames.size() - pos);
    auto room = decoder.Prepare(64);  // a socket read asks for more than arrives
    ASSERT_GE(room.size(), 64u);
    std::copy_n(kThreeFrames.begin() + static_cast<std::ptrdiff_t>(pos), n, room.begin());
    decoder.Commit(n);
    for (auto& frame : Drain(decoder)) seen.push_back(std::move(frame));
  }
  EXPECT_EQ(seen, kThreeFramesSeen);
}

TEST(FrameDecoder, DecoderRejectsLengthOverLimitBeforeAllocating) {
  FrameDecoder decoder;  // default limit: 64 MiB
  decoder.Feed(Hex("00000008 00000000"));  // one good frame first, so the offset is not trivially 4
  ASSERT_TRUE(decoder.Next().has_value());
  decoder.Feed(Hex("00000006 FFFFFFFF"));  // claims 4 GiB of payload
  EXPECT_FALSE(decoder.Next().has_value());
  ASSERT_TRUE(decoder.failed());
  EXPECT_EQ(decoder.error().kind, ErrorKind::kFrameTooLarge);
  EXPECT_EQ(decoder.error().code, 6);
  EXPECT_EQ(decoder.error().field, "payload_len");
  EXPECT_EQ(decoder.error().offset, 12u);
  EXPECT_EQ(decoder.error().detail, "4294967295 > limit 67108864");
  EXPECT_LE(decoder.buffer_capacity(), 4096u);

  // What the peer sends after the claim is dropped, not buffered.
  decoder.Feed(std::vector<std::uint8_t>(1 << 20, 0xAB));
  EXPECT_LE(decoder.buffer_capacity(), 4096u);
}

TEST(FrameDecoder, OversizedClaimIsRejectedAsSoonAsTheHeaderIsComplete) {
  FrameDecoder decoder(Limits{.max_frame_bytes = 16});
  // Header plus a megabyte in one Feed: the check happens before the megabyte is copied.
  auto bytes = Hex("0000000D 00000011");
  bytes.resize(8 + (1 << 20), 0);
  decoder.Feed(bytes);
  ASSERT_TRUE(decoder.failed());
  EXPECT_EQ(decoder.error().kind, ErrorKind::kFrameTooLarge);
  EXPECT_EQ(decoder.error().offset, 4u);
  EXPECT_LE(decoder.buffer_capacity(), 4096u);
}

TEST(FrameDecoder, FrameOfExactlyTheLimitIsAccepted) {
  FrameDecoder decoder(Limits{.max_frame_bytes = 4});
  decoder.Feed(Hex("0000001B 00000004 00000064"));
  auto frame = decoder.Next();
  ASSERT_TRUE(frame.has_value());
  EXPECT_EQ(frame->payload.size(), 4u);
}

TEST(FrameDecoder, BufferIsReusedNotRegrownForASteadyStream) {
  FrameDecoder decoder;
  Encoder encoder;
  const auto bytes = ToVector(encoder.Encode(AgentMessage{.text = std::string(100, 'm')}));
  decoder.Feed(bytes);
  ASSERT_TRUE(decoder.Next().has_value());
  const std::size_t warm_capacity = decoder.buffer_capacity();
  for (int i = 0; i < 10000; ++i) {
    // Half a frame, then the rest with the start of the next: the tail must be shifted, not grown.
    decoder.Feed(std::span(bytes).first(50));
    decoder.Feed(std::span(bytes).subspan(50));
    ASSERT_TRUE(decoder.Next().has_value());
  }
  EXPECT_EQ(decoder.buffer_capacity(), warm_capacity);
}

TEST(FrameDecoder, FinishStreamInsidePayloadIsTruncatedStream) {
  FrameDecoder decoder;
  decoder.Feed(Hex("00000008 00000000  00000006 00000018"));  // a whole frame, then a header only
  decoder.FinishStream();
  ASSERT_TRUE(decoder.Next().has_value()) << "the complete frame still comes out first";
  EXPECT_FALSE(decoder.Next().has_value());
  ASSERT_TRUE(decoder.failed());
  EXPECT_EQ(decoder.error().kind, ErrorKind::kTruncatedStream);
  EXPECT_EQ(decoder.error().code, 6);
  EXPECT_EQ(decoder.error().field, "payload");
  EXPECT_EQ(decoder.error().offset, 16u);
  EXPECT_EQ(decoder.error().detail, "stream ended after 0 of 24 payload bytes");
}

TEST(FrameDecoder, FinishStreamInsideHeaderIsTruncatedStreamWithoutCode) {
  FrameDecoder decoder;
  decoder.Feed(Hex("000000"));
  decoder.FinishStream();
  ASSERT_TRUE(decoder.failed());
  EXPECT_EQ(decoder.error().kind, ErrorKind::kTruncatedStream);
  EXPECT_EQ(decoder.error().code, 0);
  EXPECT_EQ(decoder.error().field, "header");
  EXPECT_EQ(decoder.error().offset, 0u);
}

TEST(FrameDecoder, FinishStreamBetweenFramesIsClean) {
  FrameDecoder decoder;
  decoder.Feed(kThreeFrames);
  EXPECT_EQ(Drain(decoder).size(), 3u);
  decoder.FinishStream();
  EXPECT_FALSE(decoder.failed());
  EXPECT_FALSE(decoder.Next().has_value());
}

TEST(FrameDecoder, ErrorsAreSticky) {
  FrameDecoder decoder(Limits{.max_frame_bytes = 8});
  decoder.Feed(Hex("00000006 00000009"));
  ASSERT_TRUE(decoder.failed());
  const Error first = decoder.error();
  decoder.Feed(kThreeFrames);
  EXPECT_FALSE(decoder.Next().has_value());
  decoder.FinishStream();
  EXPECT_EQ(decoder.error(), first);
  EXPECT_EQ(decoder.bytes_consumed(), 0u);
}

TEST(FrameDecoder, DescribeNamesCodeFieldOffsetDetailAndKind) {
  FrameDecoder decoder(Limits{.max_frame_bytes = 8});
  decoder.Feed(Hex("0000000D 00000009"));
  ASSERT_TRUE(decoder.failed());
  EXPECT_EQ(decoder.error().Describe(), "kEnvStep (13): payload_len at byte 4: 9 > limit 8 (frame too large)");
}

}  // namespace
}  // namespace rlbridge::wire
