// --host, --port and --session for the commands that connect to an RL-Glue core as a client
// (serve-agent, serve-env, experiment). In every command --host/--port are the address of the
// RL-Glue core, as RLGLUE_HOST/RLGLUE_PORT are for the reference programs: `core`, `check` and the
// rlglue proxies (--agent.port, --env.port) play the core and listen there; clients connect there. Defaults come from RLGLUE_HOST / RLGLUE_PORT, as for the
// reference codecs, else 127.0.0.1:4096 (PROTOCOL.md §4).
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "codec/client/connection_options.h"

namespace CLI {
class App;
}

namespace rlbridge::cli {

struct ConnectionFlags {
  std::optional<std::string> host;
  std::optional<std::uint16_t> port;
  std::string session;
  std::optional<double> connect_timeout_seconds;  // how long to keep retrying the connection
};

void AddConnectionFlags(CLI::App& command, ConnectionFlags& flags);

// Throws std::invalid_argument naming RLGLUE_PORT when the variable is set but not a port.
client::ConnectionOptions ConnectionOptionsFrom(const ConnectionFlags& flags);

}  // namespace rlbridge::cli
