// Where a client finds its core and how patiently it waits for it. The reference codecs read
// RLGLUE_HOST / RLGLUE_PORT and retry every 2 s forever (PROTOCOL.md §4); we read the same
// variables but back off exponentially and give up after a bounded total wait.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "codec/wire/limits.h"

namespace rlbridge::client {

struct ConnectionOptions {
  std::string host = "127.0.0.1";
  std::uint16_t port = 4096;
  // Sent as the handshake payload "session=<name>" so an rlbridge core groups the three clients
  // of one experiment together; empty = the reference handshake (`code, 0`), grouped by arrival.
  std::string session;
  // Connect retries: first pause, growth cap, and the total time after which Connect gives up.
  std::chrono::milliseconds first_retry_delay{10};
  std::chrono::milliseconds max_retry_delay{1000};
  std::chrono::milliseconds max_connect_wait{30'000};
  // How long to wait for each frame from the core; nullopt = forever, as the reference does.
  std::optional<std::chrono::milliseconds> reply_timeout;
  // Asked before each wait for a frame and whenever a signal interrupts it; true throws
  // ClientError{kStopped}. Without it a stop signal (its handler only records it) cannot end a
  // wait for a reply that never comes: the socket read would resume and block forever.
  std::function<bool()> stop_requested;
  wire::Limits limits;

  // Defaults overridden by RLGLUE_HOST and RLGLUE_PORT when they are set (an unparsable or
  // out-of-range port throws std::invalid_argument naming the variable).
  static ConnectionOptions FromEnvironment();

  std::string Endpoint() const { return host + ":" + std::to_string(port); }
  std::string HandshakePayload() const { return session.empty() ? std::string() : "session=" + session; }
};

}  // namespace rlbridge::client
