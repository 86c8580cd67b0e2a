#include "codec/wire/transcript.h"

#include <charconv>
#include <cstdio>
#include <cstring>

#include "codec/wire/byte_order.h"

namespace rlbridge::wire {
namespace {

std::vector<std::string_view> SplitTabs(std::string_view line, std::size_t max_fields) {
  std::vector<std::string_view> fields;
  while (fields.size() + 1 < max_fields) {
    const auto tab = line.find('\t');
    if (tab == std::string_view::npos) break;
    fields.push_back(line.substr(0, tab));
    line.remove_prefix(tab + 1);
  }
  fields.push_back(line);  // the last field keeps any further tabs (the free-text columns)
  return fields;
}

template <class T>
bool ParseNumber(std::string_view text, T& value) {
  const auto result = std::from_chars(text.data(), text.data() + text.size(), value);
  return result.ec == std::errc{} && result.ptr == text.data() + text.size();
}

bool ParseDirection(std::string_view text, Direction& direction) {
  if (text == "client->core") {
    direction = Direction::kClientToCore;
  } else if (text == "core->client") {
    direction = Direction::kCoreToClient;
  } else {
    return false;
  }
  return true;
}

bool ParseHex(std::string_view hex, std::vector<std::uint8_t>& bytes) {
  auto nibble = [](char c) -> int {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
  };
  if (hex.size() % 2 != 0) return false;
  bytes.resize(hex.size() / 2);
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    const int high = nibble(hex[2 * i]), low = nibble(hex[2 * i + 1]);
    if (high < 0 || low < 0) return false;
    bytes[i] = static_cast<std::uint8_t>(high * 16 + low);
  }
  return true;
}

// "# RL-Glue transcript: connection 2 role=agent ..." names the connection of a per-connection file.
std::optional<int> ConnectionFromHeader(std::string_view line) {
  constexpr std::string_view kPrefix = "# RL-Glue transcript: connection ";
  if (!line.starts_with(kPrefix)) return std::nullopt;
  line.remove_prefix(kPrefix.size());
  int conn = 0;
  const auto result = std::from_chars(line.data(), line.data() + line.size(), conn);
  if (result.ec != std::errc{}) return std::nullopt;
  return conn;
}

// Parses one non-comment line (the `cN` column already removed) into `record`; returns what is
// wrong, or an empty string.
std::string ParseRecord(std::string_view line, TranscriptRecord& record) {
  if (line.starts_with("#\t")) {
    const auto fields = SplitTabs(line, 5);
    if (fields.size() != 5) return "event line has " + std::to_string(fields.size()) + " columns, expected 5";
    record.is_event = true;
    if (!ParseNumber(fields[1], record.t_rel_s)) return "bad t_rel_s '" + std::string(fields[1]) + "'";
    if (!ParseDirection(fields[2], record.direction)) return "bad direction '" + std::string(fields[2]) + "'";
    record.role = fields[3];
    record.event = fields[4];
    return {};
  }
  const auto fields = SplitTabs(line, 9);
  if (fields.size() != 9) return "frame line has " + std::to_string(fields.size()) + " columns, expected 9";
  std::uint32_t payload_len = 0;
  if (!ParseNumber(fields[0], record.msg)) return "bad msg# '" + std::string(fields[0]) + "'";
  if (!ParseNumber(fields[1], record.t_rel_s)) return "bad t_rel_s '" + std::string(fields[1]) + "'";
  if (!ParseDirection(fields[2], record.direction)) return "bad direction '" + std::string(fields[2]) + "'";
  record.role = fields[3];
  if (!ParseNumber(fields[4], record.code)) return "bad code '" + std::string(fields[4]) + "'";
  record.code_name = fields[5];
  if (!ParseNumber(fields[6], payload_len)) return "bad payload_len '" + std::string(fields[6]) + "'";
  if (!ParseHex(fields[7], record.payload)) return "payload_hex is not hex";
  if (record.payload.size() != payload_len) {
    return "payload_hex holds " + std::to_string(record.payload.size()) + " bytes, payload_len says " +
           std::to_string(payload_len);
  }
  record.decoded = fields[8];
  return {};
}

std::vector<std::uint8_t> Header(std::int32_t code, std::uint32_t payload_len) {
  std::vector<std::uint8_t> bytes(8);
  detail::StoreBe32(bytes.data(), static_cast<std::uint32_t>(code));
  detail::StoreBe32(bytes.data() + 4, payload_len);
  return bytes;
}

// The role a code belongs to (PROTOCOL.md §2); kRLTerm and undefined codes belong to none.
std::optional<Role> RoleOfCode(std::int32_t code) {
  if (code >= ToInt(Code::kAgentInit) && code <= ToInt(Code::kAgentMessage)) return Role::kAgent;
  if (code >= ToInt(Code::kEnvInit) && code <= ToInt(Code::kEnvMessage)) return Role::kEnvironment;
  if (code != ToInt(Code::kRLTerm) && code >= ToInt(Code::kRLInit) && code <= ToInt(Code::kRLAgentEnd)) {
    return Role::kExperiment;
  }
  return std::nullopt;
}

}  // namespace

std::string_view DirectionName(Direction direction) {
  return direction == Direction::kClientToCore ? "client->core" : "core->client";
}

std::vector<std::uint8_t> TranscriptRecord::FrameBytes() const {
  std::vector<std::uint8_t> bytes(8 + payload.size());
  detail::StoreBe32(bytes.data(), static_cast<std::uint32_t>(code));
  detail::StoreBe32(bytes.data() + 4, static_cast<std::uint32_t>(payload.size()));
  if (!payload.empty()) std::memcpy(bytes.data() + 8, payload.data(), payload.size());
  return bytes;
}

Transcript ParseTranscript(std::string_view text) {
  Transcript transcript;
  int header_conn = 0;
  std::size_t line_number = 0;
  while (!text.empty()) {
    const auto newline = text.find('\n');
    std::string_view line = text.substr(0, newline);
    text.remove_prefix(newline == std::string_view::npos ? text.size() : newline + 1);
    ++line_number;
    if (line.ends_with('\r')) line.remove_suffix(1);
    if (line.empty()) continue;
    if (line.starts_with("# ") || line == "#") {  // a comment; "#\t" starts an event
      if (auto conn = ConnectionFromHeader(line)) header_conn = *conn;
      continue;
    }
    TranscriptRecord record;
    record.line = line_number;
    record.conn = header_conn;
    if (line.starts_with('c')) {  // session transcript: `cN` then the per-connection columns
      const auto tab = line.find('\t');
      if (tab == std::string_view::npos || !ParseNumber(line.substr(1, tab - 1), record.conn)) {
        transcript.error = "line " + std::to_string(line_number) + ": bad connection column";
        return transcript;
      }
      line.remove_prefix(tab + 1);
    }
    if (std::string problem = ParseRecord(line, record); !problem.empty()) {
      transcript.error = "line " + std::to_string(line_number) + ": " + problem;
      return transcript;
    }
    transcript.records.push_back(std::move(record));
  }
  return transcript;
}

std::vector<std::uint8_t> IncompleteFrame::Bytes() const {
  std::vector<std::uint8_t> bytes = Header(code, payload_len);
  bytes.resize(bytes.size() + captured, 0);
  return bytes;
}

std::optional<IncompleteFrame> ParseIncompleteFrame(std::string_view event) {
  IncompleteFrame frame;
  const std::string text(event);
  if (std::sscanf(text.c_str(), "INCOMPLETE frame: header code=%d len=%u but only %u payload bytes captured", &frame.code,
                  &frame.payload_len, &frame.captured) != 3) {
    return std::nullopt;
  }
  return frame;
}

std::optional<Role> RoleFromName(std::string_view name) {
  if (name == "experiment") return Role::kExperiment;
  if (name == "agent") return Role::kAgent;
  if (name == "environment") return Role::kEnvironment;
  return std::nullopt;
}

std::optional<Stream> StreamClassifier::Classify(const TranscriptRecord& frame) {
  const bool from_client = frame.direction == Direction::kClientToCore;
  bool& handshake_seen = handshake_seen_[frame.conn];
  if (from_client && !handshake_seen) {
    handshake_seen = true;
    return Stream::kConnect;
  }
  std::optional<Role> role = RoleFromName(frame.role);
  if (!role) role = RoleOfCode(frame.code);
  if (!role) return std::nullopt;
  return StreamOf(*role, from_client);
}

}  // namespace rlbridge::wire
