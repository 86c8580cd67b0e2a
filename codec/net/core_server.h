// An RL-Glue 3 core that serves many sessions and survives its peers: `rlbridge core` is this
// class plus flags. Everything asynchronous, one io_context per thread.
//
// Ports and threads. The core listens on one port or several (ServerOptions::ports). Each port is
// its own grouping scope: a session is formed only of connections that came in on the same port,
// which is how unmodified reference experiments (who send no session name and can only choose
// RLGLUE_PORT) run side by side: one port each. A port and every connection and session it
// accepts live on one io_context, run by one thread; ports are dealt round-robin over
// ServerOptions::threads io_contexts. So a session never moves between threads and nothing of a
// session is shared with another thread (only the counters below, which are atomic).
//
// Sources. A connection from a source that ServerOptions::allow does not allow is closed at
// accept, before a byte is read, with one warning naming the address and the --allow to add.
//
// Sessions. Every connection first sends its handshake (connection type 1/2/3, any payload;
// nothing is sent back). It then joins a session by this rule (session_grouping.h):
//   * payload "session=<name>" -> the session of that name (created by its first member);
//   * any other payload (the reference codecs send none) -> the oldest anonymous session still
//     forming that lacks this role, else a new one. A second anonymous agent while a session is
//     forming therefore starts the next session; it never replaces the first agent (the
//     reference core would kick the first one out).
//   * a named connection for a session that is running or already has that role is rejected
//     (kRLTerm and close for an agent/environment, close for an experiment).
// A session starts when it has all three roles and relays exactly as the reference core does
// (codec/relay). A client that sends no handshake within handshake_timeout is closed; it never
// holds up anyone else.
//
// Ending. A normal end (experiment closes or sends kRLTerm, or Stop()) and a fault of one peer
// (disconnect, reset, reply or idle timeout, unknown or mismatched code, truncated frame, count
// over the limits) end that session alone: agent and environment are sent kRLTerm and closed
// (a peer that is gone is just closed), the experiment connection is closed, and one log line
// names the session, the peer, its role and address, the message and the reason. A forming
// session whose peer leaves or misbehaves just frees that place.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "codec/net/server_options.h"

namespace boost::asio {
class io_context;
}

namespace rlbridge::net {

class CoreServer {
 public:
  // Binds and listens at once, so bound_port() is known before Run(). Throws std::runtime_error
  // ("cannot listen on 127.0.0.1:4096: Address already in use") when it cannot.
  explicit CoreServer(ServerOptions options);
  ~CoreServer();
  CoreServer(const CoreServer&) = delete;
  CoreServer& operator=(const CoreServer&) = delete;

  std::uint16_t bound_port() const;  // the first port's
  std::vector<std::uint16_t> bound_ports() const;  // every port, in the order given

  // Serves on the calling thread (and threads - 1 more) until Stop() or until every port has served
  // its `sessions` sessions and every connection is closed.
  void Run();
  // From any thread: stop accepting, end every session as at a normal end.
  void Stop();

  // The first thread's io_context (the calling thread's in Run), for work that must share it, e.g.
  // a signal_set (cancel it in on_finished, which runs there).
  boost::asio::io_context& io_context();

  // Safe from any thread.
  int sessions_started() const;
  int sessions_ended() const;

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rlbridge::net
