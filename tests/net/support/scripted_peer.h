// A raw agent or environment for fault tests: it answers the core with deterministic frames
// over a RawConnection until a chosen step, misbehaves there in one chosen way, and reports
// exactly how its connection ended (kRLTerm then close, close without kRLTerm, still open).
#pragma once

#include <cstdint>
#include <string>
#include <thread>
#include <vector>

#include "codec/wire/codes.h"
#include "tests/net/support/raw_connection.h"

namespace rlbridge::testing {

enum class Misbehaviour {
  kNone,
  kReplyWithUnknownCode,   // answers with code 99 (err-env-replies-wrong-code)
  kReplyWithCountOverLimit,  // env step reply claiming numInts = 1,000,001 (err-env-count-over-1e6)
  kCloseInsteadOfReply,    // closes the socket (err-*-disconnects-mid-episode)
  kShutdownWriteInsteadOfReply,  // half-open: FIN, but keeps reading
  kHeaderThenClose,        // a reply header with its payload missing, then close
  kOversizedLength,        // a reply header claiming 0xFFFFFFFF payload bytes, socket kept open
  kStall,                  // never replies, socket kept open
};

struct PeerScript {
  wire::Role role = wire::Role::kEnvironment;  // kAgent or kEnvironment
  std::string session;                         // empty: reference handshake `code, 0`
  int episode_length = 5;                      // env: terminal at this step; 0 = never
  Misbehaviour misbehaviour = Misbehaviour::kNone;
  int misbehave_at_step = 0;                   // 1-based kEnvStep / kAgentStep request count
};

struct PeerOutcome {
  enum class End {
    kTermThenClose,     // got kRLTerm, answered `35, 0`, then the core closed: a clean end
    kClosedWithoutTerm,  // the core closed (EOF/reset) without sending kRLTerm first
    kTermButStillOpen,  // kRLTerm came but the core did not close within the deadline
    kStillOpen,         // neither kRLTerm nor close within the deadline
    kBadFrame,          // the core sent something this role cannot decode
    kClosedByUs,        // the misbehaviour was to close: nothing more to observe
  } end = End::kStillOpen;
  int step_requests = 0;  // kEnvStep / kAgentStep requests received
  bool misbehaved = false;
  std::string detail;     // the last event, for assertion messages
};

std::string Describe(const PeerOutcome& outcome);

class ScriptedPeer {
 public:
  // Connects and sends the handshake before returning (arrival order is the caller's order),
  // then serves on a thread.
  ScriptedPeer(std::uint16_t port, PeerScript script);
  ~ScriptedPeer();
  ScriptedPeer(const ScriptedPeer&) = delete;
  ScriptedPeer& operator=(const ScriptedPeer&) = delete;

  // Waits for the serving thread (each read inside is bounded, so this is bounded too).
  PeerOutcome Finish();

 private:
  void Serve();
  // The reply to one request frame, or empty to misbehave instead.
  Bytes Reply(const Bytes& request);
  void Misbehave(std::int32_t request_code);
  void ObserveEnding();

  PeerScript script_;
  RawConnection connection_;
  PeerOutcome outcome_;
  int t_ = 0;                 // env: steps into the current episode
  std::int32_t last_action_ = 0;
  std::thread thread_;
};

// The experiment side in raw bytes: requests go out as hand-built frames, replies come back whole.
class RawExperiment {
 public:
  RawExperiment(std::uint16_t port, const std::string& session);
  // Sends `code` with `payload` and reads the next frame (or the close, or the deadline).
  ReadResult Call(wire::Code code, std::span<const std::uint8_t> payload = {});
  RawConnection& connection() { return connection_; }

 private:
  RawConnection connection_;
};

}  // namespace rlbridge::testing
