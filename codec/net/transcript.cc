#include "codec/net/transcript.h"

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace rlbridge::net {
namespace {

constexpr const char* kColumns = "msg#  t_rel_s  direction  role  code  code_name  payload_len  payload_hex  decoded";

}  // namespace

SessionTranscript::SessionTranscript(std::filesystem::path dir, std::string label, Clock::time_point start,
                                     wire::Limits limits)
    : dir_(std::move(dir)), label_(std::move(label)), start_(start), limits_(limits) {
  std::error_code ec;
  std::filesystem::create_directories(dir_, ec);
  const auto path = dir_ / (label_ + ".session.txt");
  session_file_.open(path);
  if (!session_file_) {
    Fail(path);
    return;
  }
  session_file_ << "# RL-Glue session transcript (rlbridge core): all connections merged in the order the core saw them\n"
                << "# columns: conn#  then the per-connection columns (" << kColumns << ")\n";
}

void SessionTranscript::Fail(const std::filesystem::path& path) {
  if (!ok_) return;
  ok_ = false;
  error_ = "cannot write " + path.string() + ": " + std::strerror(errno);
}

int SessionTranscript::AddConnection(wire::Role role) {
  const int number = static_cast<int>(connections_.size()) + 1;
  auto& entry = connections_.emplace_back(ConnectionFile{role, {}, 0});
  if (!ok_) return number;
  const auto path = dir_ / (label_ + ".conn" + std::to_string(number) + "-" + std::string(wire::RoleName(role)) + ".txt");
  entry.file.open(path);
  if (!entry.file) {
    Fail(path);
    return number;
  }
  entry.file << "# RL-Glue transcript (rlbridge core): connection " << number << " role=" << wire::RoleName(role)
             << " (core port is the server side)\n"
             << "# columns: " << kColumns << "\n"
             << "# '#' lines are connection events seen by the core (SYN = accepted, FIN, RST)\n";
  return number;
}

std::string SessionTranscript::Seconds(Clock::time_point when) const {
  char text[32];
  std::snprintf(text, sizeof text, "%.6f", std::chrono::duration<double>(when - start_).count());
  return text;
}

void SessionTranscript::WriteLine(int connection, const std::string& line) {
  if (!ok_ || connection < 1 || connection > static_cast<int>(connections_.size())) return;
  connections_[connection - 1].file << line << '\n';
  session_file_ << 'c' << connection << '\t' << line << '\n';
}

void SessionTranscript::RecordFrame(int connection, Direction direction, bool handshake, std::int32_t code,
                                    std::span<const std::uint8_t> payload, Clock::time_point when) {
  if (!ok_ || connection < 1 || connection > static_cast<int>(connections_.size())) return;
  auto& entry = connections_[connection - 1];
  std::string line = std::to_string(++entry.frames);
  line.append("\t").append(Seconds(when));
  line.append("\t").append(DirectionName(direction));
  line.append("\t").append(wire::RoleName(entry.role));
  line.append("\t").append(std::to_string(code));
  line.append("\t").append(TranscriptCodeName(handshake, code));
  line.append("\t").append(std::to_string(payload.size()));
  line.append("\t").append(HexBytes(payload));
  line.append("\t").append(DecodePayloadText(entry.role, direction, handshake, code, payload, limits_));
  WriteLine(connection, line);
}

void SessionTranscript::RecordEvent(int connection, Direction direction, std::string_view event,
                                    Clock::time_point when) {
  if (!ok_ || connection < 1 || connection > static_cast<int>(connections_.size())) return;
  std::string line = "#\t" + Seconds(when);
  line.append("\t").append(DirectionName(direction));
  line.append("\t").append(wire::RoleName(connections_[connection - 1].role));
  line.append("\t").append(event);
  WriteLine(connection, line);
}

void SessionTranscript::Flush() {
  session_file_.flush();
  for (auto& entry : connections_) entry.file.flush();
}

}  // namespace rlbridge::net
