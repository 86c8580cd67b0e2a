#include "tools/cli/connection_flags.h"

#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>

#include <CLI/CLI.hpp>

namespace rlbridge::cli {

void AddConnectionFlags(CLI::App& command, ConnectionFlags& flags) {
  command.add_option("--host", flags.host,
                     "the RL-Glue core's address, which this client connects to (default: RLGLUE_HOST, else 127.0.0.1)");
  command.add_option("--port", flags.port,
                     "the RL-Glue core's port, which this client connects to (default: RLGLUE_PORT, else 4096)")
      ->check(CLI::Range(1, 65535));
  command.add_option("--session", flags.session,
                     "session name sent in the handshake, so an rlbridge core groups this experiment's clients");
  command.add_option("--connect-timeout", flags.connect_timeout_seconds,
                     "seconds to keep retrying while no core answers (default 30)")
      ->check(CLI::NonNegativeNumber);
}

client::ConnectionOptions ConnectionOptionsFrom(const ConnectionFlags& flags) {
  client::ConnectionOptions options;
  try {
    options = client::ConnectionOptions::FromEnvironment();
  } catch (const std::invalid_argument&) {
    if (!flags.port) throw;  // a bad RLGLUE_PORT only matters when --port does not replace it
    if (const char* host = std::getenv("RLGLUE_HOST"); host != nullptr && *host != '\0') options.host = host;
  }
  if (flags.host) options.host = *flags.host;
  if (flags.port) options.port = *flags.port;
  options.session = flags.session;
  if (flags.connect_timeout_seconds)
    options.max_connect_wait = std::chrono::milliseconds(static_cast<std::int64_t>(*flags.connect_timeout_seconds * 1000));
  return options;
}

}  // namespace rlbridge::cli
