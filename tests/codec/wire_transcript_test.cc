// Reading the traces' transcript format: per-connection and session files, events, notes.
#include <gtest/gtest.h>

#include "codec/wire/transcript.h"
#include "codec/wire/format.h"
#include "codec/wire/transcript_replay.h"

namespace rlbridge::wire {
namespace {

constexpr std::string_view kConnection =
    "# RL-Glue transcript: connection 2 role=agent (core port is the server side)\n"
    "# columns: msg#  t_rel_s  direction  role  code  code_name  payload_len  payload_hex  decoded\n"
    "#\t0.487267\tclient->core\tagent\tSYN\n"
    "1\t0.5\tclient->core\tagent\t2\tkAgentConnection\t0\t\t\n"
    "2\t1.25\tcore->client\tagent\t7\tkAgentEnd\t8\t3ff0000000000000\tf64=1.0\n"
    "#\t1.3\tcore->client\tagent\tINCOMPLETE frame: header code=6 len=24 but only 0 payload bytes captured\n";

TEST(WireTranscript, ConnectionFileGivesFramesAndEventsWithTheHeadersConnection) {
  const Transcript t = ParseTranscript(kConnection);
  ASSERT_TRUE(t.ok()) << t.error;
  ASSERT_EQ(t.records.size(), 4u);
  EXPECT_TRUE(t.records[0].is_event);
  EXPECT_EQ(t.records[0].event, "SYN");
  const TranscriptRecord& end = t.records[2];
  EXPECT_FALSE(end.is_event);
  EXPECT_EQ(end.conn, 2);
  EXPECT_EQ(end.msg, 2);
  EXPECT_EQ(end.line, 5u);
  EXPECT_EQ(end.direction, Direction::kCoreToClient);
  EXPECT_EQ(end.role, "agent");
  EXPECT_EQ(end.code, 7);
  EXPECT_EQ(end.decoded, "f64=1.0");
  EXPECT_EQ(end.FrameBytes(), (std::vector<std::uint8_t>{0, 0, 0, 7, 0, 0, 0, 8, 0x3f, 0xf0, 0, 0, 0, 0, 0, 0}));

  auto incomplete = ParseIncompleteFrame(t.records[3].event);
  ASSERT_TRUE(incomplete.has_value());
  EXPECT_EQ(incomplete->code, 6);
  EXPECT_EQ(incomplete->payload_len, 24u);
  EXPECT_EQ(incomplete->Bytes(), (std::vector<std::uint8_t>{0, 0, 0, 6, 0, 0, 0, 24}));
}

TEST(WireTranscript, SessionFileTakesTheConnectionFromItsFirstColumn) {
  const Transcript t = ParseTranscript(
      "# RL-Glue session transcript\n"
      "c3\t#\t1.0\tclient->core\texperiment\tSYN\n"
      "c3\t1\t1.0\tclient->core\texperiment\t1\tkExperimentConnection\t0\t\t\n");
  ASSERT_TRUE(t.ok()) << t.error;
  ASSERT_EQ(t.records.size(), 2u);
  EXPECT_EQ(t.records[1].conn, 3);
  EXPECT_EQ(t.records[1].code, 1);
}

TEST(WireTranscript, MalformedLinesAreReportedWithTheirNumber) {
  EXPECT_EQ(ParseTranscript("1\t0.5\tclient->core\tagent\t2\tkAgentConnection\t2\t00\t\n").error,
            "line 1: payload_hex holds 1 bytes, payload_len says 2");
  EXPECT_EQ(ParseTranscript("# c\n1\t0.5\tsideways\tagent\t2\tx\t0\t\t\n").error, "line 2: bad direction 'sideways'");
  EXPECT_EQ(ParseTranscript("1\t0.5\n").error, "line 1: frame line has 2 columns, expected 9");
}

TEST(WireTranscript, ClassifierTakesTheFirstClientFrameAsHandshakeThenRoleAndDirection) {
  StreamClassifier classifier;
  TranscriptRecord record{.conn = 1, .direction = Direction::kClientToCore, .role = "environment", .code = 3};
  EXPECT_EQ(classifier.Classify(record), Stream::kConnect);
  record.code = 13;
  EXPECT_EQ(classifier.Classify(record), Stream::kEnvReply);
  record.direction = Direction::kCoreToClient;
  EXPECT_EQ(classifier.Classify(record), Stream::kEnvRequest);
  // A connection without a valid handshake: the code's family decides, kRLTerm cannot.
  TranscriptRecord unknown{.conn = 2, .direction = Direction::kCoreToClient, .role = "unknown", .code = 4};
  EXPECT_EQ(classifier.Classify(unknown), Stream::kAgentRequest);
  unknown.code = 35;
  EXPECT_EQ(classifier.Classify(unknown), std::nullopt);
}

TEST(WireTranscript, ReplayerReportsTheIncompleteFrameAsTruncatedStream) {
  const Transcript t = ParseTranscript(kConnection);
  TranscriptReplayer replayer;
  std::vector<ReplayOutcome> outcomes;
  for (const auto& record : t.records) {
    if (auto outcome = replayer.Replay(record)) outcomes.push_back(std::move(*outcome));
  }
  ASSERT_EQ(outcomes.size(), 3u);
  EXPECT_EQ(ToString(*outcomes[1].message), "AgentEnd reward=1");
  ASSERT_TRUE(outcomes[2].error.has_value());
  EXPECT_EQ(outcomes[2].error->kind, ErrorKind::kTruncatedStream);
  EXPECT_EQ(outcomes[2].error->offset, 16u + 8u);  // after the 16-byte kAgentEnd frame and a header
  EXPECT_TRUE(replayer.Finish().empty()) << "the truncated stream was already finished";
}

}  // namespace
}  // namespace rlbridge::wire
