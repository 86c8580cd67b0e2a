// The accept loop every single-peer listener shares (the rlglue proxies' RemotePeer, `rlbridge
// check`'s ProbeLink): until the deadline, take connections, refuse sources the allow-list does not
// admit, and keep waiting past a connection that closes or sends no valid RL-Glue handshake (a port
// scanner, a readiness probe, a stray HTTP client). Each such connection costs one log line with
// its address and nothing else; the first connection whose first frame parses as a handshake
// (wire::Connect, connection type 1, 2 or 3) is the peer.
//
// Candidates are watched together with the listening socket (one poll), so a connection that
// connects and stays silent cannot keep the real peer out: the peer's handshake wins whenever it
// comes, and silent candidates are closed when the peer is chosen or the deadline passes.
#pragma once

#include <chrono>
#include <optional>
#include <string>
#include <string_view>

#include <boost/asio/ip/tcp.hpp>

#include "codec/net/allow_list.h"
#include "codec/wire/frame_decoder.h"
#include "codec/wire/limits.h"
#include "codec/wire/messages.h"

namespace rlbridge::proxies {

struct AcceptedPeer {
  explicit AcceptedPeer(boost::asio::io_context& io, const wire::Limits& limits) : socket(io), frames(limits) {}
  boost::asio::ip::tcp::socket socket;
  // Holds whatever the peer sent after its handshake (an experiment's RL_init may come with it).
  wire::FrameDecoder frames;
  wire::Connect handshake;
  std::string address;  // "127.0.0.1:51234"
};

struct AcceptOptions {
  // Who speaks in the log lines: "rlglue agent proxy", "rlbridge check".
  std::string listener_name;
  net::AllowList allow = net::AllowList::LoopbackOnly();
  // How the user widens `allow`, for the refusal line: "--allow NETWORK", "--agent.allow NETWORKS".
  std::string allow_flag = "--allow NETWORK";
  wire::Limits limits;
  // nullopt = wait forever.
  std::optional<std::chrono::steady_clock::time_point> give_up_at;
};

// The peer, or nullopt when the deadline passed first. Throws std::runtime_error when the listening
// socket itself fails. The acceptor stays open; the caller closes it (one peer per run).
std::optional<AcceptedPeer> AcceptHandshakingPeer(boost::asio::ip::tcp::acceptor& acceptor,
                                                  const AcceptOptions& options);

// "127.0.0.1:51234" (IPv4-mapped IPv6 shown as IPv4).
std::string EndpointText(const boost::asio::ip::tcp::endpoint& endpoint);

}  // namespace rlbridge::proxies
