// --record: one session's traffic as plain-text transcripts in the format of
// shared/interop/traces (README there): `<label>.connN-<role>.txt` per connection and
// `<label>.session.txt` with every line of the session prefixed by `cN`, in the order the core
// saw them, so a failing session can be diffed against a reference one (ignore the t_rel_s
// column and the `#` event lines).
//
// Differences from the reference files, by construction: the decoded column is the codec's own
// notation (codec/wire/format.h), the byte columns are the reference's; N is the order in which connections
// joined the session (the handshake), not the order of their SYN; t_rel_s counts from the accept
// of the session's first connection; `#` lines are the events the core observes (SYN = accepted,
// FIN client->core = end of stream, FIN core->client = we closed, RST = the connection failed);
// a frame is stamped when the core takes it from its buffer, which for frames an experiment sends
// before the session is complete is when the session starts.
#pragma once

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <span>
#include <string>
#include <vector>

#include "codec/net/frame_text.h"
#include "codec/wire/codes.h"
#include "codec/wire/limits.h"

namespace rlbridge::net {

class SessionTranscript {
 public:
  using Clock = std::chrono::steady_clock;

  // Opens `<dir>/<label>.session.txt`; on failure ok() is false and error() says why.
  SessionTranscript(std::filesystem::path dir, std::string label, Clock::time_point start, wire::Limits limits);

  bool ok() const { return ok_; }
  const std::string& error() const { return error_; }

  // A new connection of the session: returns its number N and opens its file.
  int AddConnection(wire::Role role);

  void RecordFrame(int connection, Direction direction, bool handshake, std::int32_t code,
                   std::span<const std::uint8_t> payload, Clock::time_point when);
  void RecordEvent(int connection, Direction direction, std::string_view event, Clock::time_point when);

  // Flushes every file (also done by the destructor).
  void Flush();

 private:
  struct ConnectionFile {
    wire::Role role;
    std::ofstream file;
    int frames = 0;
  };
  void WriteLine(int connection, const std::string& line);
  std::string Seconds(Clock::time_point when) const;
  void Fail(const std::filesystem::path& path);

  std::filesystem::path dir_;
  std::string label_;
  Clock::time_point start_;
  wire::Limits limits_;
  std::ofstream session_file_;
  std::vector<ConnectionFile> connections_;
  bool ok_ = true;
  std::string error_;
};

}  // namespace rlbridge::net
