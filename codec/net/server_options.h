// What `rlbridge core` (and an in-process CoreServer) can be told: where to listen, how many
// sessions to serve, the deadlines, the transcript folder and the wire limits.
#pragma once

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>

#include "codec/wire/codes.h"
#include "codec/wire/limits.h"

namespace rlbridge::net {

struct ServerOptions {
  // Loopback unless told otherwise (the reference binds every interface; we do not by default).
  std::string host = std::string(wire::kDefaultHost);
  std::uint16_t port = wire::kDefaultPort;  // 0 = an ephemeral port, see CoreServer::bound_port()
  // 0 = serve until Stop(); N = stop taking connections once N sessions have started and return
  // from Run() when they have ended (1 = one session, like rl_glue).
  int sessions = 0;

  // Deadlines (a zero duration turns one off).
  // From accept to a complete handshake frame: a client that connects and says nothing is dropped.
  std::chrono::milliseconds handshake_timeout{5000};
  // For each request to an agent or environment. Off by default: an env step may take long.
  std::chrono::milliseconds reply_timeout{0};
  // A started session whose experiment sends no request for this long is ended.
  std::chrono::milliseconds idle_timeout{0};
  // How long the last frames of a closing connection (kRLTerm) may take before it is cut.
  std::chrono::milliseconds close_timeout{2000};

  // Non-empty: write each session's traffic as transcripts here (format of shared/interop/traces).
  std::filesystem::path record_dir;

  wire::Limits limits;

  // Called on the server's thread once it will serve nothing more (Stop(), or `sessions`
  // sessions ended); lets a caller cancel its own pending work (e.g. a signal_set) so Run returns.
  std::function<void()> on_finished;
};

}  // namespace rlbridge::net
