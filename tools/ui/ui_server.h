// The HTTP + WebSocket server of `rlbridge ui` and `rlbridge core --ui` (Boost.Beast on Asio, one
// thread): the embedded page (embedded_assets.h), /api/... answered by a Backend, /ws for live
// messages. The API is tools/ui/API.md.
//
// Security (issue 10): binds 127.0.0.1 by default; any other bind needs a token on every request
// (?token=, Authorization: Bearer, or the cookie set after the first ?token=), compared in constant
// time, 401 otherwise. On every bind a request whose Origin is not this server's Host is refused
// (403), so another site open in the browser can neither start experiments nor read the stream.
// Request header, body and WebSocket messages have size limits (431/413, close 1009); connections
// are limited (503); each WebSocket client has a bounded send queue, and a slow one loses messages,
// never stalls the backend or other clients.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "tools/ui/ui_backend.h"

namespace rlbridge::ui {

struct ServerLimits {
  std::size_t max_header_bytes = 8 * 1024;
  std::size_t max_body_bytes = 64 * 1024;
  std::size_t max_websocket_message_bytes = 16 * 1024;
  std::size_t max_connections = 64;
  std::size_t max_websockets = 32;              // of max_connections: the rest stay for HTTP
  std::size_t max_connections_per_source = 16;  // from one address beyond loopback
  std::size_t max_queued_messages = 64;  // per WebSocket client
};

struct ServerOptions {
  std::string host = "127.0.0.1";
  std::uint16_t port = 8080;  // 0: any free port
  // Required when host is not loopback: empty there means "make one" (NewAccessToken).
  std::optional<std::string> token;
  ServerLimits limits;
};

class UiServer {
 public:
  // Binds and listens at once. Throws std::runtime_error ("cannot listen on 127.0.0.1:8080:
  // Address already in use") when it cannot.
  UiServer(ServerOptions options, Backend& backend);
  ~UiServer();
  UiServer(const UiServer&) = delete;
  UiServer& operator=(const UiServer&) = delete;

  std::uint16_t port() const;
  // "http://127.0.0.1:PORT/", with "?token=..." when a token is required.
  std::string Url() const;
  // Serves on the calling thread until Stop(); SIGINT/SIGTERM stop it too when handle_signals.
  void Run(bool handle_signals = false);
  // From any thread.
  void Stop();

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rlbridge::ui
