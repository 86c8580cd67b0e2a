// Replays every reference transcript (../shared/interop/traces, README.md there) through the
// codec: each recorded frame decodes to a typed message of its stream and re-encodes to the
// identical bytes; each direction's whole byte stream, split at random points, decodes to the same
// messages; the error scenarios produce the typed errors the reference core tripped over.
#include <gtest/gtest.h>

#include <cctype>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <regex>
#include <sstream>

#include "codec/wire/stream.h"
#include "codec/wire/transcript.h"
#include "codec/wire/transcript_replay.h"
#include "tests/codec/wire_test_util.h"
#include "tests/support/shared_data.h"

namespace rlbridge::wire {
namespace {

namespace fs = std::filesystem;
using testing::ToVector;

const fs::path kTraces = fs::path(RLBRIDGE_SHARED_DIR) / "interop" / "traces";

std::string ReadFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<fs::path> TracesMatching(const std::regex& name) {
  std::vector<fs::path> paths;
  for (const auto& entry : fs::directory_iterator(kTraces)) {
    if (std::regex_match(entry.path().filename().string(), name)) paths.push_back(entry.path());
  }
  std::sort(paths.begin(), paths.end());
  return paths;
}

// Frame lines as the README defines them, counted from the raw text (not by the parser under test):
// after the optional session column `cN`, a frame line starts with its msg#, an event with '#'.
std::size_t CountFrameLines(const std::string& text) {
  std::size_t count = 0;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    if (line.starts_with('c')) line.erase(0, line.find('\t') + 1);
    count += !line.empty() && std::isdigit(static_cast<unsigned char>(line[0]));
  }
  return count;
}

// The typed errors the error scenarios must produce, by file and msg#. Offsets are stream offsets
// of the offending field within the frame's direction, summed by hand from the transcripts.
struct ExpectedError {
  std::string file;
  int msg;
  ErrorKind kind;
  std::int32_t code;
  std::string field;
  std::uint64_t offset;
};
const std::vector<ExpectedError> kExpectedErrors{
    // env->core: handshake 8 + kEnvInit reply 8+134 + kEnvStart reply 8+16 + kEnvStep reply 8+28 = 210;
    // then the header (8), terminal (4) and reward (8): numInts = 1000001 at 230.
    {"err-env-count-over-1e6.conn1-environment.txt", 9, ErrorKind::kCountOverLimit, 13, "observation.numInts", 230},
    // exp->core: handshake, kRLInit, kRLStart, 8 bytes each.
    {"err-unknown-code-from-exp.conn3-experiment.txt", 6, ErrorKind::kUnknownCode, 99, "code", 24},
    {"err-env-replies-wrong-code.conn1-environment.txt", 9, ErrorKind::kUnknownCode, 99, "code", 210},
    {"err-silent-connect-and-unknown-conn-type.conn4-unknown.txt", 1, ErrorKind::kUnknownConnectionType, 7, "code", 0},
};
const ExpectedError* FindExpected(const std::string& file, int msg) {
  for (const auto& e : kExpectedErrors) {
    if (e.file == file && e.msg == msg) return &e;
  }
  return nullptr;
}

// One direction of one connection, as recorded.
struct Direction1 {
  std::vector<Stream> streams;                         // per frame
  std::vector<std::vector<std::uint8_t>> frames;       // per frame: header + payload
  std::vector<std::optional<Error>> errors;            // per frame, from the frame-by-frame pass
  std::vector<std::vector<std::uint8_t>> reencoded;    // per frame; empty when it failed to parse
  std::optional<IncompleteFrame> incomplete;           // the peer died inside a frame
  std::uint64_t bytes = 0;
};

struct Totals {
  std::size_t files = 0, frames = 0, frame_lines = 0, errors_seen = 0, truncations = 0;
  std::size_t resent_after_term = 0;  // Java/Python components answering kRLTerm with their last reply
};

// Decodes `direction`'s concatenated bytes fed in chunks from `chunk_size`, and compares every
// frame's outcome with the frame-by-frame pass.
template <class ChunkSize>
void ExpectSameWhenStreamed(const std::string& what, const Direction1& direction, ChunkSize chunk_size) {
  std::vector<std::uint8_t> stream;
  for (const auto& frame : direction.frames) stream.insert(stream.end(), frame.begin(), frame.end());
  if (direction.incomplete) {
    const auto partial = direction.incomplete->Bytes();
    stream.insert(stream.end(), partial.begin(), partial.end());
  }

  FrameDecoder decoder;
  Encoder encoder;
  AnyMessage message;
  std::size_t index = 0;
  auto drain = [&] {
    while (auto frame = decoder.Next()) {
      ASSERT_LT(index, direction.frames.size()) << what;
      auto error = Parse(direction.streams[index], *frame, Limits{}, message);
      EXPECT_EQ(error, direction.errors[index]) << what << " frame " << index;
      if (!error) {
        EXPECT_EQ(ToVector(Encode(encoder, message)), direction.reencoded[index]) << what << " frame " << index;
      }
      ++index;
    }
  };
  for (std::size_t pos = 0; pos < stream.size();) {
    const std::size_t n = std::min(stream.size() - pos, chunk_size());
    decoder.Feed(std::span(stream).subspan(pos, n));
    pos += n;
    drain();
  }
  decoder.FinishStream();
  drain();
  EXPECT_EQ(index, direction.frames.size()) << what;
  if (direction.incomplete) {
    ASSERT_TRUE(decoder.failed()) << what;
    EXPECT_EQ(decoder.error().kind, ErrorKind::kTruncatedStream) << what;
    EXPECT_EQ(decoder.error().code, direction.incomplete->code) << what;
    EXPECT_EQ(decoder.error().offset, direction.bytes + 8) << what << ": offset of the missing payload";
  } else {
    EXPECT_FALSE(decoder.failed()) << what << ": " << decoder.error().Describe();
  }
}

void ReplayConnection(const fs::path& path, Totals& totals) {
  const std::string file = path.filename().string();
  const std::string text = ReadFile(path);
  const Transcript transcript = ParseTranscript(text);
  ASSERT_TRUE(transcript.ok()) << file << ": " << transcript.error;
  totals.files += 1;
  totals.frame_lines += CountFrameLines(text);

  std::map<Direction, Direction1> directions;
  StreamClassifier classifier;
  Encoder encoder;
  bool term_sent = false;  // core -> client kRLTerm seen
  for (const TranscriptRecord& record : transcript.records) {
    Direction1& direction = directions[record.direction];
    if (record.is_event) {
      if (auto incomplete = ParseIncompleteFrame(record.event)) direction.incomplete = incomplete;
      continue;
    }
    ++totals.frames;
    const auto stream = classifier.Classify(record);
    ASSERT_TRUE(stream.has_value()) << file << " #" << record.msg << ": no stream for role " << record.role;

    const Frame frame{.code = record.code, .payload = record.payload, .offset = direction.bytes};
    AnyMessage message;
    auto error = Parse(*stream, frame, Limits{}, message);
    const ExpectedError* expected = FindExpected(file, record.msg);
    if (expected) {
      ASSERT_TRUE(error.has_value()) << file << " #" << record.msg << " should fail";
      EXPECT_EQ(error->kind, expected->kind) << file << " #" << record.msg << ": " << error->Describe();
      EXPECT_EQ(error->code, expected->code) << error->Describe();
      EXPECT_EQ(error->field, expected->field) << error->Describe();
      EXPECT_EQ(error->offset, expected->offset) << error->Describe();
      ++totals.errors_seen;
    } else {
      EXPECT_FALSE(error.has_value()) << file << " #" << record.msg << ": " << error->Describe();
    }

    const auto bytes = record.FrameBytes();
    std::vector<std::uint8_t> reencoded;
    if (!error) {
      reencoded = ToVector(Encode(encoder, message));
      EXPECT_EQ(reencoded, bytes) << file << " #" << record.msg << " does not re-encode to its own bytes";
    }
    if (*stream == Stream::kAgentRequest || *stream == Stream::kEnvRequest) {
      term_sent = term_sent || record.code == ToInt(Code::kRLTerm);
    } else if (term_sent && record.code != ToInt(Code::kRLTerm) && record.direction == Direction::kClientToCore) {
      ++totals.resent_after_term;
    }
    direction.streams.push_back(*stream);
    direction.frames.push_back(bytes);
    direction.errors.push_back(std::move(error));
    direction.reencoded.push_back(std::move(reencoded));
    direction.bytes += bytes.size();
  }

  for (const auto& [dir, direction] : directions) {
    const std::string what = file + " " + std::string(DirectionName(dir));
    totals.truncations += direction.incomplete ? 1 : 0;
    ExpectSameWhenStreamed(what + " 1 byte at a time", direction, [] { return std::size_t{1}; });
    for (unsigned seed : {1u, 2u, 3u, 4u}) {
      std::mt19937 rng(seed);
      const std::size_t max_chunk = std::size_t{1} << (2 * seed + 1);  // 8, 32, 128, 512
      ExpectSameWhenStreamed(what + " seed " + std::to_string(seed), direction,
                             [&] { return 1 + std::size_t{rng()} % max_chunk; });
    }
  }
}

TEST(WireReplay, EveryConnectionTranscriptDecodesAndReencodesByteForByte) {
  RLBRIDGE_SKIP_WITHOUT_SHARED(kTraces);
  const auto paths = TracesMatching(std::regex(R"(.*\.conn[0-9]+-[a-z]+\.txt)"));
  Totals totals;
  for (const auto& path : paths) {
    ReplayConnection(path, totals);
    if (HasFatalFailure()) return;
  }
  std::cout << "[ replayed ] " << totals.files << " connection transcripts, " << totals.frames << " frames, "
            << totals.errors_seen << " expected errors, " << totals.truncations << " truncated streams, "
            << totals.resent_after_term << " replies re-sent after kRLTerm\n";
  EXPECT_GT(totals.files, 0u);
  EXPECT_GT(totals.frames, 0u);
  EXPECT_EQ(totals.frames, totals.frame_lines) << "every frame line must have been replayed";
  EXPECT_EQ(totals.errors_seen, kExpectedErrors.size()) << "an expected error scenario was not found";
  EXPECT_EQ(totals.truncations, 3u) << "the three INCOMPLETE frames (two disconnects, the silent connection)";
  EXPECT_GT(totals.resent_after_term, 0u) << "the Java/Python re-send quirk is in the traces";
}

TEST(WireReplay, SessionTranscriptsReplayWithTheSameErrors) {
  RLBRIDGE_SKIP_WITHOUT_SHARED(kTraces);
  std::size_t frames = 0, frame_lines = 0;
  std::vector<ErrorKind> kinds;
  for (const auto& path : TracesMatching(std::regex(R"(.*\.session\.txt)"))) {
    const std::string text = ReadFile(path);
    const Transcript transcript = ParseTranscript(text);
    ASSERT_TRUE(transcript.ok()) << path << ": " << transcript.error;
    frame_lines += CountFrameLines(text);
    TranscriptReplayer replayer;
    for (const auto& record : transcript.records) {
      auto outcome = replayer.Replay(record);
      frames += record.is_event ? 0 : 1;
      if (outcome && outcome->error) kinds.push_back(outcome->error->kind);
      if (outcome && !record.is_event) {
        EXPECT_TRUE(outcome->message || outcome->error) << path << " line " << record.line;
      }
    }
    for (const auto& truncated : replayer.Finish()) kinds.push_back(truncated.error->kind);
  }
  EXPECT_GT(frames, 0u);
  EXPECT_EQ(frames, frame_lines);
  std::sort(kinds.begin(), kinds.end());
  EXPECT_EQ(kinds, (std::vector<ErrorKind>{ErrorKind::kUnknownCode, ErrorKind::kUnknownCode,
                                           ErrorKind::kUnknownConnectionType, ErrorKind::kCountOverLimit,
                                           ErrorKind::kTruncatedStream, ErrorKind::kTruncatedStream,
                                           ErrorKind::kTruncatedStream}));
}

}  // namespace
}  // namespace rlbridge::wire
