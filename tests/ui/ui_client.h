// A small Beast client for the ui protocol tests: one HTTP request per connection, and a
// WebSocket whose reads give up after a bounded wait (so a broken server fails a test instead of
// hanging it; no test asserts a time).
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

namespace rlbridge::ui::testing {

struct HttpReply {
  unsigned status = 0;
  std::map<std::string, std::string> headers;  // lower-case names
  std::string body;
  nlohmann::json Json() const { return nlohmann::json::parse(body, nullptr, false); }
};

HttpReply Http(std::uint16_t port, const std::string& method, const std::string& target, const std::string& body = {},
               const std::map<std::string, std::string>& headers = {});
inline HttpReply Get(std::uint16_t port, const std::string& target) { return Http(port, "GET", target); }
inline HttpReply Post(std::uint16_t port, const std::string& target, const std::string& body) {
  return Http(port, "POST", target, body, {{"Content-Type", "application/json"}});
}

class WebSocket {
 public:
  // Connects to ws://127.0.0.1:PORT/ws (target may carry ?token=); throws on a refused handshake.
  explicit WebSocket(std::uint16_t port, const std::string& target = "/ws");
  ~WebSocket();
  void Send(const std::string& text);
  // Send, but false instead of an exception when the server closed meanwhile.
  bool TrySend(const std::string& text);
  // The next message, or nullopt when the connection closed or `wait` passed.
  std::optional<std::string> Read(std::chrono::milliseconds wait = std::chrono::seconds(20));
  // Reads until a JSON message satisfies `match` (returns it) or nothing more comes.
  std::optional<nlohmann::json> ReadUntil(const std::function<bool(const nlohmann::json&)>& match,
                                          std::chrono::milliseconds wait = std::chrono::seconds(20));
  // The close code the server sent, after Read returned nullopt.
  int close_code() const;
  std::string close_reason() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rlbridge::ui::testing
