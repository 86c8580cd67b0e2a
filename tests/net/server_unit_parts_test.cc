// The pure parts of codec/net: the session grouping rule, the latency summary and the
// transcript text.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <vector>

#include "codec/net/frame_text.h"
#include "codec/net/latency_summary.h"
#include "codec/net/session_grouping.h"
#include "codec/wire/encoder.h"
#include "codec/wire/format.h"

namespace rlbridge::net {
namespace {

using wire::Role;

TEST(SessionNameFromHandshake, SessionPrefixNamesTheSession) {
  EXPECT_EQ(SessionNameFromHandshake("session=bench-1"), "bench-1");
}

TEST(SessionNameFromHandshake, EmptyOtherOrNamelessPayloadsAreAnonymous) {
  EXPECT_EQ(SessionNameFromHandshake(""), std::nullopt);
  EXPECT_EQ(SessionNameFromHandshake("hello"), std::nullopt);
  EXPECT_EQ(SessionNameFromHandshake("session="), std::nullopt);
  EXPECT_EQ(SessionNameFromHandshake("Session=x"), std::nullopt);
}

SessionSlots Forming(std::uint64_t id, std::optional<std::string> name, bool experiment, bool agent, bool env) {
  return SessionSlots{.id = id, .name = std::move(name), .started = false, .has_experiment = experiment,
                      .has_agent = agent, .has_environment = env};
}

TEST(PlaceConnection, FirstConnectionCreatesASession) {
  EXPECT_EQ(PlaceConnection(Role::kAgent, std::nullopt, {}).kind, Placement::Kind::kCreate);
  EXPECT_EQ(PlaceConnection(Role::kAgent, "a", {}).kind, Placement::Kind::kCreate);
}

TEST(PlaceConnection, AnonymousJoinsTheOldestFormingSessionThatLacksItsRole) {
  const std::vector<SessionSlots> sessions = {Forming(1, std::nullopt, false, true, false),
                                              Forming(2, std::nullopt, false, false, false)};
  auto env = PlaceConnection(Role::kEnvironment, std::nullopt, sessions);
  EXPECT_EQ(env.kind, Placement::Kind::kJoin);
  EXPECT_EQ(env.session_id, 1u);
  auto second_agent = PlaceConnection(Role::kAgent, std::nullopt, sessions);
  EXPECT_EQ(second_agent.kind, Placement::Kind::kJoin);
  EXPECT_EQ(second_agent.session_id, 2u);
}

TEST(PlaceConnection, SecondAnonymousAgentStartsANewSessionRatherThanReplacingTheFirst) {
  const std::vector<SessionSlots> sessions = {Forming(1, std::nullopt, false, true, true)};
  EXPECT_EQ(PlaceConnection(Role::kAgent, std::nullopt, sessions).kind, Placement::Kind::kCreate);
}

TEST(PlaceConnection, SecondExperimentStartsANewSessionOrIsRejectedByName) {
  const std::vector<SessionSlots> anonymous = {Forming(1, std::nullopt, true, false, false)};
  EXPECT_EQ(PlaceConnection(Role::kExperiment, std::nullopt, anonymous).kind, Placement::Kind::kCreate);
  const std::vector<SessionSlots> named = {Forming(3, "b", true, false, false)};
  auto placement = PlaceConnection(Role::kExperiment, "b", named);
  EXPECT_EQ(placement.kind, Placement::Kind::kReject);
  EXPECT_EQ(placement.reason, "session 'b' already has an experiment");
}

TEST(PlaceConnection, AnonymousNeverJoinsANamedOrStartedSession) {
  auto started = Forming(2, std::nullopt, true, false, true);
  started.started = true;
  const std::vector<SessionSlots> sessions = {Forming(1, "a", false, false, false), started};
  EXPECT_EQ(PlaceConnection(Role::kAgent, std::nullopt, sessions).kind, Placement::Kind::kCreate);
}

TEST(PlaceConnection, NamedJoinsItsSessionWhateverTheOrder) {
  const std::vector<SessionSlots> sessions = {Forming(1, std::nullopt, false, false, false),
                                              Forming(2, "b", true, false, false)};
  auto placement = PlaceConnection(Role::kAgent, "b", sessions);
  EXPECT_EQ(placement.kind, Placement::Kind::kJoin);
  EXPECT_EQ(placement.session_id, 2u);
}

TEST(PlaceConnection, NamedDuplicateRoleIsRejected) {
  const std::vector<SessionSlots> sessions = {Forming(4, "b", false, true, false)};
  auto placement = PlaceConnection(Role::kAgent, "b", sessions);
  EXPECT_EQ(placement.kind, Placement::Kind::kReject);
  EXPECT_EQ(placement.session_id, 4u);
  EXPECT_EQ(placement.reason, "session 'b' already has an agent");
}

TEST(PlaceConnection, NamedConnectionForARunningSessionIsRejected) {
  auto running = Forming(4, "b", true, true, true);
  running.started = true;
  const std::vector<SessionSlots> sessions = {running};
  auto placement = PlaceConnection(Role::kExperiment, "b", sessions);
  EXPECT_EQ(placement.kind, Placement::Kind::kReject);
  EXPECT_EQ(placement.reason, "session 'b' is already running");
}

TEST(SessionNames, LogFormEscapesAndFileFormReplacesUnsafeBytes) {
  EXPECT_EQ(PrintableName("a b\n'"), "a b\\x0a\\x27");
  EXPECT_EQ(FileSafeName("../x y"), ".._x_y");
}

TEST(SummarizeLatencies, MeanAndNearestRankP99) {
  std::vector<float> samples;
  for (int i = 1; i <= 200; ++i) samples.push_back(static_cast<float>(i));
  const auto summary = SummarizeLatencies(samples);
  EXPECT_EQ(summary.count, 200u);
  EXPECT_DOUBLE_EQ(summary.mean_us, 100.5);
  EXPECT_FLOAT_EQ(static_cast<float>(summary.p99_us), 198.0f);
}

TEST(SummarizeLatencies, OneSampleIsItsOwnP99AndNoSamplesGiveZeros) {
  const std::vector<float> one = {7.0f};
  EXPECT_FLOAT_EQ(static_cast<float>(SummarizeLatencies(one).p99_us), 7.0f);
  EXPECT_EQ(SummarizeLatencies({}).count, 0u);
}

// Deterministic, heavy-tailed step latencies in ns: 5 us to about 5 ms, a few far out.
std::vector<std::uint64_t> KnownLatencies() {
  std::vector<std::uint64_t> samples;
  std::uint64_t state = 12345;
  for (int i = 0; i < 100'000; ++i) {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    const double u = static_cast<double>(state >> 11) / 9007199254740992.0;  // [0, 1)
    samples.push_back(5'000 + static_cast<std::uint64_t>(20'000.0 * std::pow(u, 8.0) * (i % 997 == 0 ? 250.0 : 1.0)));
  }
  return samples;
}

LatencySummary ExactSummary(std::vector<std::uint64_t> samples_ns) {
  std::sort(samples_ns.begin(), samples_ns.end());
  const auto rank = static_cast<std::size_t>(std::ceil(0.99 * static_cast<double>(samples_ns.size())));
  const long double sum = std::accumulate(samples_ns.begin(), samples_ns.end(), 0.0L);
  return {.count = samples_ns.size(),
          .mean_us = static_cast<double>(sum / samples_ns.size()) / 1000.0,
          .p99_us = static_cast<double>(samples_ns[rank - 1]) / 1000.0};
}

TEST(LatencyHistogram, P99IsNeverBelowTheExactValueAndAtMostOneSixteenthAbove) {
  const auto samples = KnownLatencies();
  LatencyHistogram histogram;
  for (std::uint64_t ns : samples) histogram.Add(std::chrono::nanoseconds(ns));
  const LatencySummary exact = ExactSummary(samples);
  const LatencySummary got = histogram.Summary();
  EXPECT_EQ(got.count, exact.count);
  EXPECT_NEAR(got.mean_us, exact.mean_us, 1e-9 * exact.mean_us);
  EXPECT_GE(got.p99_us, exact.p99_us);
  EXPECT_LT(got.p99_us, exact.p99_us * (1.0 + 1.0 / 16.0));
}

TEST(LatencyHistogram, DurationsBelowSixteenNanosecondsAreExact) {
  LatencyHistogram histogram;
  for (int ns = 1; ns <= 15; ++ns) histogram.Add(std::chrono::nanoseconds(ns));
  EXPECT_DOUBLE_EQ(histogram.Summary().p99_us, 0.015);
  EXPECT_DOUBLE_EQ(histogram.Summary().mean_us, 0.008);
}

TEST(LatencyHistogram, OneSampleIsItsOwnP99AndNoSamplesGiveZeros) {
  LatencyHistogram histogram;
  EXPECT_EQ(histogram.Summary().count, 0u);
  EXPECT_EQ(histogram.Summary().p99_us, 0.0);
  histogram.Add(std::chrono::nanoseconds(123'457));
  EXPECT_DOUBLE_EQ(histogram.Summary().p99_us, 123.457);  // capped at the largest sample
}

TEST(LatencyHistogram, EveryBucketHoldsItsRangeAndIsAtMostOneSixteenthWide) {
  for (std::size_t bucket = 0; bucket + 1 < LatencyHistogram::kBuckets; ++bucket) {
    const std::uint64_t lower = LatencyHistogram::LowerEdge(bucket), upper = LatencyHistogram::UpperEdge(bucket);
    ASSERT_EQ(LatencyHistogram::BucketOf(lower), bucket);
    ASSERT_EQ(LatencyHistogram::BucketOf(upper - 1), bucket);
    ASSERT_EQ(LatencyHistogram::BucketOf(upper), bucket + 1);
    if (bucket >= 16) {
      ASSERT_LE(static_cast<double>(upper) / static_cast<double>(lower), 1.0 + 1.0 / 16.0);
    }
  }
  EXPECT_EQ(LatencyHistogram::BucketOf(~std::uint64_t{0}), LatencyHistogram::kBuckets - 1);
}

TEST(LatencyHistogram, MemoryIsFixedWhateverTheNumberOfSamples) {
  EXPECT_LE(sizeof(LatencyHistogram), 8u * 1024u);
  LatencyHistogram histogram;
  for (int i = 0; i < 1'000'000; ++i) histogram.Add(std::chrono::nanoseconds(40'000 + i % 1000));
  EXPECT_EQ(histogram.Summary().count, 1'000'000u);
}

std::vector<std::uint8_t> PayloadOf(std::span<const std::uint8_t> frame) { return {frame.begin() + 8, frame.end()}; }

// The decoded column of a --record transcript is the codec's own notation (codec/wire/format.h).
TEST(DecodePayloadText, UsesTheCodecsFormatNotation) {
  wire::Encoder encoder;
  const wire::ExperimentReply step =
      wire::RLStepReply{0, 0.1, wire::AbstractType{{1}, {}, {}}, wire::AbstractType{{1}, {0.5}, "ab"}};
  EXPECT_EQ(DecodePayloadText(Role::kExperiment, Direction::kCoreToClient, false, 22, PayloadOf(encoder.Encode(step)), {}),
            wire::ToString(step));
  const wire::AgentRequest message = wire::AgentMessage{"hi\tthere"};
  EXPECT_EQ(DecodePayloadText(Role::kAgent, Direction::kCoreToClient, false, 10, PayloadOf(encoder.Encode(message)), {}),
            wire::ToString(message));
  const wire::ExperimentRequest episode = wire::RLEpisode{3};
  EXPECT_EQ(DecodePayloadText(Role::kExperiment, Direction::kClientToCore, false, 27, PayloadOf(encoder.Encode(episode)), {}),
            wire::ToString(episode));
  const wire::EnvReply big = wire::EnvStepResult{1, 7.8125e147, wire::AbstractType{{}, {1e-300}, {}}};
  EXPECT_EQ(DecodePayloadText(Role::kEnvironment, Direction::kClientToCore, false, 13, PayloadOf(encoder.Encode(big)), {}),
            wire::ToString(big));
  const wire::Connect handshake{1, "session=a"};
  EXPECT_EQ(DecodePayloadText(Role::kExperiment, Direction::kClientToCore, true, 1, PayloadOf(encoder.Encode(handshake)), {}),
            wire::ToString(handshake));
}

TEST(DecodePayloadText, StaysOneLineWhateverTheStringHolds) {
  wire::Encoder encoder;
  const wire::AgentRequest message = wire::AgentMessage{"a\tb\nc"};
  const std::string text =
      DecodePayloadText(Role::kAgent, Direction::kCoreToClient, false, 10, PayloadOf(encoder.Encode(message)), {});
  EXPECT_EQ(text.find_first_of("\t\n"), std::string::npos) << text;
}

TEST(DecodePayloadText, UnknownCodesAndBadPayloadsAreMarkedNotHidden) {
  const std::vector<std::uint8_t> five = {1, 2, 3, 4, 5};
  EXPECT_EQ(DecodePayloadText(Role::kExperiment, Direction::kClientToCore, false, 99, five, {}), "unparsed(5 bytes)");
  EXPECT_EQ(DecodePayloadText(Role::kEnvironment, Direction::kClientToCore, false, 12, five, {}).rfind("undecodable(", 0),
            0u);
}

TEST(TranscriptCodeName, HandshakeIsNamedAsAConnectionType) {
  EXPECT_EQ(TranscriptCodeName(true, 3), "kEnvironmentConnection");
  EXPECT_EQ(TranscriptCodeName(true, 7), "UNKNOWN_CONNECTION_TYPE");
  EXPECT_EQ(TranscriptCodeName(false, 13), "kEnvStep");
  EXPECT_EQ(TranscriptCodeName(false, 99), "UNKNOWN");
}

TEST(HexBytes, LowercaseTwoDigitsPerByte) {
  const std::vector<std::uint8_t> bytes = {0x00, 0x0f, 0xa0, 0xff};
  EXPECT_EQ(HexBytes(bytes), "000fa0ff");
}

}  // namespace
}  // namespace rlbridge::net
