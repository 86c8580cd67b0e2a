// Playing a recorded reference session (shared/interop/traces) into a live core: the recorded
// client frames go out on real connections in the causal order of the session transcript, and
// every frame the core sends must be byte-identical to the recorded one.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "codec/wire/transcript.h"
#include "tests/net/support/raw_connection.h"

namespace rlbridge::testing {

// RLBRIDGE_SHARED_DIR "/interop/traces", or nullopt (with the path it looked at) when absent.
struct TracesLocation {
  std::string path;
  bool present = false;
};
TracesLocation Traces();

struct ScenarioEntry {
  std::string name;
  int core_exit_status = -1;
  std::vector<std::string> connections;
};
// index.json of the traces folder; empty if it is missing or does not parse.
std::vector<ScenarioEntry> LoadScenarioIndex(const std::string& traces_dir);

// The session transcript of a scenario, parsed with the codec's transcript reader; the parse
// error (or the read error) is in Transcript::error.
wire::Transcript LoadSessionTranscript(const std::string& traces_dir, const std::string& name);

struct ReplayResult {
  bool ok = true;
  std::string failure;          // the first divergence: transcript line, connection, expected vs got
  int client_frames_sent = 0;
  int core_frames_matched = 0;
  int closes_seen = 0;
};

// Replays `session` against the core listening on 127.0.0.1:port. Each record is handled in
// transcript order, which is capture order: a client frame is sent only after every core frame
// before it in the transcript has been received on its connection. A client FIN becomes a
// half-close (we keep reading), a core FIN must be read as EOF, a core RST as EOF or reset.
// Client frames recorded after the core closed that connection (the C codec's late answer to
// kRLTerm) are sent too, but a failed send there is expected and ignored.
ReplayResult ReplaySession(std::uint16_t port, const wire::Transcript& session);

// Plays only the clients' side of `session`, as the recorded programs did whatever the core
// answered: connect at each client SYN, send each client frame, half-close at each client FIN,
// close at each client RST; nothing the core sends is read or compared. For scenarios where our
// core rightly answers differently from the reference (err-silent-connect-and-unknown-conn-type).
// The connections are returned still open on our side (half-closed where the client sent FIN).
std::vector<std::unique_ptr<RawConnection>> PlayClientSide(std::uint16_t port, const wire::Transcript& session);

}  // namespace rlbridge::testing
