// Reading the reference wire transcripts (shared/interop/traces/README.md, "Transcript format"):
// tab-separated text, one line per frame or TCP event, for one connection (`.connN-role.txt`) or
// a whole session (`.session.txt`, first column `cN`). Pure text parsing: no files, no sockets.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "codec/wire/codes.h"
#include "codec/wire/stream.h"

namespace rlbridge::wire {

enum class Direction : std::uint8_t { kClientToCore, kCoreToClient };
std::string_view DirectionName(Direction direction);  // "client->core" / "core->client"

struct TranscriptRecord {
  std::size_t line = 0;     // 1-based line number in the text
  int conn = 0;             // connection number: the `cN` column, or the per-connection header
  bool is_event = false;    // a '#' line: TCP event (SYN, FIN, RST) or framing note
  int msg = 0;              // frame number within the connection (0 for events)
  double t_rel_s = 0;
  Direction direction = Direction::kClientToCore;
  std::string role = {};    // "experiment", "agent", "environment" or "unknown"
  // Frames only:
  std::int32_t code = 0;
  std::string code_name = {};
  std::vector<std::uint8_t> payload = {};  // payload_len bytes, from payload_hex
  std::string decoded = {};  // the recorder's rendering; informative only
  // Events only: "SYN", "FIN", "INCOMPLETE frame: header code=6 len=24 but only 0 payload ..."
  std::string event = {};

  std::vector<std::uint8_t> FrameBytes() const;  // be32 code | be32 payload_len | payload
};

struct Transcript {
  std::vector<TranscriptRecord> records;
  std::string error;  // empty when every line parsed; else names the line and what is wrong
  bool ok() const { return error.empty(); }
};

Transcript ParseTranscript(std::string_view text);

// An "INCOMPLETE frame" note: a peer died after writing only part of a frame.
struct IncompleteFrame {
  std::int32_t code = 0;
  std::uint32_t payload_len = 0;
  std::uint32_t captured = 0;  // payload bytes that did arrive (their values are not recorded)
  std::vector<std::uint8_t> Bytes() const;  // the header, then `captured` placeholder bytes
};
std::optional<IncompleteFrame> ParseIncompleteFrame(std::string_view event);

// "experiment" / "agent" / "environment" -> Role; "unknown" and anything else -> nullopt.
std::optional<Role> RoleFromName(std::string_view name);

// Which stream each recorded frame of a transcript is on. A client's first frame is its
// handshake; later frames follow the role column and the direction. A connection without a valid
// handshake (role "unknown") gets the role its codes belong to, when they belong to one.
class StreamClassifier {
 public:
  std::optional<Stream> Classify(const TranscriptRecord& frame);

 private:
  std::map<int, bool> handshake_seen_;  // by connection number
};

}  // namespace rlbridge::wire
