// The checker's end of one RL-Glue connection: listen on host:port, accept one client, read its
// handshake, then frames in both directions with a deadline on every read.
//
// Why not proxies/remote_peer.h: RemotePeer turns every off-protocol event into an exception and
// hides the frames, which is right for a proxy but not for a checker. The checker has to look at
// what a component really sent: the frame that answers kRLTerm (`35, 0` or a re-sent reply),
// bytes beyond a reply (the Java codec's UTF-16 string lengths), and requests whose code it does
// not know in advance (an experiment program). So this class reports outcomes as values.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "codec/net/allow_list.h"
#include "codec/wire/frame_decoder.h"
#include "codec/wire/limits.h"
#include "codec/wire/messages.h"

namespace rlbridge::conformance {

// What one read produced.
struct Received {
  enum class Kind : std::uint8_t {
    kFrame,        // a whole frame: code and payload
    kClosed,       // the peer closed the connection between frames
    kTimedOut,     // nothing (or only part of a frame) within the deadline
    kUndecodable,  // the framing itself is broken (a length over the limit, a frame cut by EOF)
    kSocketError,  // reset or another socket error
  };
  Kind kind = Kind::kClosed;
  std::int32_t code = 0;
  std::vector<std::uint8_t> payload;
  std::string detail;  // for everything but kFrame: what happened, on one line

  // The frame as a wire::Frame for wire::Parse (valid while this object lives).
  wire::Frame AsFrame() const { return wire::Frame{.code = code, .payload = payload, .offset = 0}; }
  // Header and payload as they were on the wire, for a byte-exact comparison of two frames.
  std::vector<std::uint8_t> WholeFrame() const;
};

// "10 s", "0.25 s": how every deadline is written in a check's why.
std::string SecondsText(std::chrono::milliseconds duration);

class ProbeLink {
 public:
  explicit ProbeLink(wire::Limits limits = {});
  ~ProbeLink();
  ProbeLink(const ProbeLink&) = delete;
  ProbeLink& operator=(const ProbeLink&) = delete;

  // Binds and listens; returns the bound port (the chosen one for port 0). Throws
  // std::runtime_error saying which address could not be bound. Accept admits only sources in
  // `allow`.
  std::uint16_t Listen(const std::string& host, std::uint16_t port,
                       net::AllowList allow = net::AllowList::LoopbackOnly());

  // Waits for the first client whose first frame is a handshake; refused sources and connections
  // that close or send something else (port probes) are logged and skipped
  // (proxies/peer_acceptor.h). nullopt with `why` set when none came in time. Stops listening.
  std::optional<wire::Connect> Accept(std::chrono::milliseconds timeout, std::string& why);

  // One whole frame. Returns false (with `why`) when the peer has gone.
  bool Send(std::span<const std::uint8_t> frame, std::string& why);

  // The next frame, waiting at most `deadline` for it to be complete.
  Received Receive(std::chrono::milliseconds deadline);

  // Bytes the peer sent beyond the frames taken so far, waiting up to `grace` for the first of
  // them: a reply should be exactly one frame.
  std::size_t UnrequestedBytes(std::chrono::milliseconds grace);

  void Close();
  bool connected() const;
  // "127.0.0.1:51234", or "" before Accept.
  const std::string& peer_address() const { return peer_address_; }

 private:
  struct Sockets;
  // Reads what is there into the decoder, waiting up to `deadline`; nullopt when the time ran
  // out, else the byte count (0 = EOF) or an error in `why`.
  std::optional<std::size_t> ReadSome(std::chrono::steady_clock::time_point give_up_at, std::string& why);

  wire::Limits limits_;
  net::AllowList allow_ = net::AllowList::LoopbackOnly();
  std::unique_ptr<Sockets> sockets_;
  wire::FrameDecoder frames_;
  std::string peer_address_;
};

}  // namespace rlbridge::conformance
