#include "tests/net/support/trace_replay.h"

#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>

#include <nlohmann/json.hpp>

#include "tests/net/support/raw_connection.h"

namespace rlbridge::testing {

namespace {

std::string Abbreviated(const Bytes& bytes) {
  const std::string hex = Hex(bytes);
  return hex.size() <= 160 ? hex : hex.substr(0, 160) + "... (" + std::to_string(bytes.size()) + " bytes)";
}

std::string Where(const wire::TranscriptRecord& record) {
  return "transcript line " + std::to_string(record.line) + " (c" + std::to_string(record.conn) + " " + record.role +
         (record.is_event ? " " + record.event : " msg " + std::to_string(record.msg) + " " + record.code_name) + ")";
}

struct Connection {
  std::unique_ptr<RawConnection> socket;
  bool closed_by_core = false;  // the transcript has shown the core's FIN/RST on it already
};

class Replayer {
 public:
  explicit Replayer(std::uint16_t port) : port_(port) {}

  ReplayResult Run(const wire::Transcript& session) {
    for (const wire::TranscriptRecord& record : session.records) {
      if (!Handle(record)) break;
    }
    return result_;
  }

 private:
  bool Fail(const wire::TranscriptRecord& record, const std::string& what) {
    result_.ok = false;
    result_.failure = Where(record) + ": " + what;
    return false;
  }

  bool Handle(const wire::TranscriptRecord& record) {
    Connection& connection = connections_[record.conn];
    const bool from_client = record.direction == wire::Direction::kClientToCore;
    if (record.is_event) return HandleEvent(record, connection, from_client);
    if (!connection.socket) return Fail(record, "frame on a connection that has no SYN before it");
    if (from_client) {
      const Bytes frame = record.FrameBytes();
      if (!connection.socket->Send(frame) && !connection.closed_by_core) {
        return Fail(record, "the core refused a client frame: " + connection.socket->last_error());
      }
      ++result_.client_frames_sent;
      return true;
    }
    const Bytes expected = record.FrameBytes();
    const ReadResult got = connection.socket->ReadFrame();
    if (got.kind != ReadResult::Kind::kFrame) {
      return Fail(record, "expected frame " + Abbreviated(expected) + ", got " + got.Describe());
    }
    if (got.frame != expected) {
      return Fail(record, "frame differs:\n  expected " + Abbreviated(expected) + "\n  got      " + Abbreviated(got.frame));
    }
    ++result_.core_frames_matched;
    return true;
  }

  bool HandleEvent(const wire::TranscriptRecord& record, Connection& connection, bool from_client) {
    if (record.event == "SYN") {
      if (from_client) connection.socket = std::make_unique<RawConnection>(port_);
      return true;
    }
    if (record.event == "SYN-ACK") return true;
    if (!connection.socket) return Fail(record, "event on a connection that has no SYN before it");
    if (record.event == "FIN" && from_client) {
      connection.socket->ShutdownWrite();
      return true;
    }
    if (record.event == "RST" && from_client) return true;  // our sockets close gracefully instead
    if (record.event == "FIN" || record.event == "RST") {
      const ReadResult got = connection.socket->ReadFrame();
      const bool acceptable = got.kind == ReadResult::Kind::kEof ||
                              (record.event == "RST" && got.kind == ReadResult::Kind::kReset);
      if (!acceptable) return Fail(record, "expected the core to close this connection, got " + got.Describe());
      connection.closed_by_core = true;
      ++result_.closes_seen;
      return true;
    }
    return Fail(record, "event '" + record.event + "' has no place in a normal session");
  }

  std::uint16_t port_;
  std::map<int, Connection> connections_;
  ReplayResult result_;
};

}  // namespace

TracesLocation Traces() {
  const std::string path = std::string(RLBRIDGE_SHARED_DIR) + "/interop/traces";
  return {path, std::filesystem::exists(path + "/index.json")};
}

std::vector<ScenarioEntry> LoadScenarioIndex(const std::string& traces_dir) {
  std::ifstream in(traces_dir + "/index.json");
  if (!in) return {};
  const nlohmann::json index = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
  std::vector<ScenarioEntry> entries;
  if (!index.is_array()) return entries;
  for (const auto& item : index) {
    ScenarioEntry entry;
    entry.name = item.value("name", "");
    entry.core_exit_status = item.value("core_exit_status", -1);
    entry.connections = item.value("connections", std::vector<std::string>{});
    entries.push_back(std::move(entry));
  }
  return entries;
}

wire::Transcript LoadSessionTranscript(const std::string& traces_dir, const std::string& name) {
  const std::string path = traces_dir + "/" + name + ".session.txt";
  std::ifstream in(path);
  if (!in) return {.records = {}, .error = "cannot read " + path};
  std::stringstream text;
  text << in.rdbuf();
  return wire::ParseTranscript(text.str());
}

ReplayResult ReplaySession(std::uint16_t port, const wire::Transcript& session) { return Replayer(port).Run(session); }

std::vector<std::unique_ptr<RawConnection>> PlayClientSide(std::uint16_t port, const wire::Transcript& session) {
  std::map<int, std::unique_ptr<RawConnection>> connections;
  for (const wire::TranscriptRecord& record : session.records) {
    if (record.direction != wire::Direction::kClientToCore) continue;
    auto& connection = connections[record.conn];
    if (record.is_event && record.event == "SYN") {
      connection = std::make_unique<RawConnection>(port);
      continue;
    }
    if (!connection) continue;
    if (!record.is_event) {
      connection->Send(record.FrameBytes());  // a core that already closed it makes this fail: fine
    } else if (record.event == "FIN") {
      connection->ShutdownWrite();
    } else if (record.event == "RST") {
      connection->Close();
    }
  }
  std::vector<std::unique_ptr<RawConnection>> open;
  for (auto& [number, connection] : connections) open.push_back(std::move(connection));
  return open;
}

}  // namespace rlbridge::testing
