// The accepting side of one RL-Glue connection, for the proxies that play the core's role towards a
// remote agent or environment (RLGlueAgent, RLGlueEnvironment): listen on host:port, accept exactly
// one client, check its handshake names the role we wait for, then blocking request/reply.
//
//   RemotePeer peer{wire::Role::kAgent, "agent proxy"};
//   peer.Listen({.port = 0});                 // prints "rlglue proxy listening on 127.0.0.1:<port> for an agent"
//   peer.Accept();                            // one client, its handshake read and checked
//   peer.Send(encoder.EncodeString(wire::Code::kAgentInit, spec), wire::Code::kAgentInit);
//   peer.ReceiveReply(wire::Code::kAgentInit, reply);   // same code as the request, or a clear error
//
// Every failure is a std::runtime_error on one line saying who (the remote's role and address),
// which message, what happened and what to do next; after one, the connection is closed and
// connected() is false, so a later ExperimentEnded does not talk to a dead peer. Frames go out with
// one write each (header and payload together, TCP_NODELAY), and the receive buffer is reused, so a
// warm connection does not allocate per step.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "codec/net/allow_list.h"
#include "codec/wire/codes.h"
#include "codec/wire/frame_decoder.h"
#include "codec/wire/limits.h"
#include "codec/wire/parse.h"
#include "core/parameter.h"
#include "core/rng.h"

namespace rlbridge::proxies {

struct PeerOptions {
  std::string host = std::string(wire::kDefaultHost);
  // Source networks admitted at accept; `allow_given` false = the default (loopback only), and then
  // Listen refuses a host beyond loopback (net::RequireAllowListForBind).
  net::AllowList allow = net::AllowList::LoopbackOnly();
  bool allow_given = false;
  // 0 = an ephemeral port, printed when bound.
  std::uint16_t port = wire::kDefaultPort;
  // How long Accept waits for the remote to connect and send its handshake; nullopt = forever.
  std::optional<std::chrono::milliseconds> accept_timeout = std::chrono::seconds(60);
  // How long each reply may take; nullopt = forever, as the reference core waits.
  std::optional<std::chrono::milliseconds> reply_timeout;
  wire::Limits limits;
};

class RemotePeer {
 public:
  // `remote_role`: the client we accept (kAgent or kEnvironment). `proxy_name` ("rlglue agent
  // proxy") says in errors who was waiting.
  RemotePeer(wire::Role remote_role, std::string proxy_name);
  ~RemotePeer();
  RemotePeer(const RemotePeer&) = delete;
  RemotePeer& operator=(const RemotePeer&) = delete;

  // Binds and listens, then prints `rlglue proxy listening on <host>:<port> for an <role>` to
  // stderr (at info level), so users and tests learn an ephemeral port. Throws if the address
  // cannot be bound. A no-op while listening or connected.
  void Listen(const PeerOptions& options);
  bool listening() const;
  // The bound port while listening or connected; 0 before Listen.
  std::uint16_t port() const { return bound_port_; }

  // Waits for one client and reads its handshake (Listen first if not listening). A connection from
  // a source `allow` does not admit is refused, and one that closes or sends no valid handshake (a
  // port probe) is logged and skipped (proxies/peer_acceptor.h). Throws on the accept timeout or a
  // handshake of another role. Stops listening afterwards: one remote per connection, as the
  // reference core closes its listener.
  void Accept();
  bool connected() const;

  // One whole frame (from wire::Encoder); `request` names it in errors.
  void Send(std::span<const std::uint8_t> frame, wire::Code request);

  // Reads the reply to `request` into `out` (AgentReply or EnvReply). Throws if the remote closes,
  // is silent past the reply timeout, answers with another code, or sends bytes that do not decode.
  // Parsing into the same `out` each time reuses its vectors.
  template <class Reply>
  void ReceiveReply(wire::Code request, Reply& out) {
    const wire::Frame frame = ReceiveFrame(request);
    if (frame.code != wire::ToInt(request)) FailWrongCode(request, frame.code);
    if (auto error = wire::Parse(frame, options_.limits, out)) FailUndecodable(request, *error);
  }

  // The end of a session as the reference core ends it: kRLTerm, then whatever the remote answers
  // (the C codec `35, 0`, Java and Python their previous reply) is read and ignored for a moment,
  // then the connection is closed. Never throws: the run is over either way.
  void Terminate();
  void Close();

  // "remote agent at 127.0.0.1:51234 (rlglue agent proxy on 127.0.0.1:4096)": the start of every
  // error.
  const std::string& who() const { return who_; }
  const std::string& proxy_name() const { return proxy_name_; }
  wire::Role remote_role() const { return remote_role_; }
  const PeerOptions& options() const { return options_; }

  // Closes the connection and throws std::runtime_error "<who>: <what>; <consequence>; <fix>". The
  // consequence is that the run ends with the reports written so far; `fix` defaults to checking
  // the remote program.
  [[noreturn]] void Fail(const std::string& what, const std::string& fix = {});

 private:
  struct Sockets;

  wire::Frame ReceiveFrame(wire::Code request);
  // Bytes read into the decoder, 0 on EOF; throws when the deadline (if any) passes first.
  std::size_t ReadSome(std::optional<std::chrono::milliseconds> deadline, wire::Code request);
  void CheckRole(const wire::Connect& handshake);
  [[noreturn]] void FailWrongCode(wire::Code request, std::int32_t code);
  [[noreturn]] void FailUndecodable(wire::Code request, const wire::Error& error);
  std::string RoleText() const;

  wire::Role remote_role_;
  std::string proxy_name_;
  PeerOptions options_;
  std::unique_ptr<Sockets> sockets_;
  wire::FrameDecoder frames_;
  std::uint16_t bound_port_ = 0;
  std::string who_;
};

// ---- What both proxies share.

// The proxy parameters, declared on the component that owns them:
//   host, port (0 = ephemeral), allow (source networks, comma-separated; empty = loopback only),
//   accept_timeout (s, 0 = forever), reply_timeout (s, 0 = no limit), seed_remote (send the remote
//   `rlbridge/1 hello` at connection and seed it if it can be seeded; off by default, so a stock
//   program gets only the messages it asked for).
// They take effect at the next connection, hence Changeable::kBeforeStart.
class ListenParameters {
 public:
  explicit ListenParameters(Parametrized* owner);
  PeerOptions Options() const;
  bool SeedRemote() const { return seed_remote_; }

 private:
  Parameter<std::string> host_;
  Parameter<int> port_;
  Parameter<std::string> allow_;
  Parameter<double> accept_timeout_;
  Parameter<double> reply_timeout_;
  Parameter<bool> seed_remote_;
};

// A 64-bit seed for the remote's `rlbridge/1 seed N`, drawn from the proxy's own stream, so one
// master seed reproduces the remote's randomness too.
std::uint64_t DrawSeed(Rng& rng);

}  // namespace rlbridge::proxies
