// `rlbridge core`: a drop-in RL-Glue 3 core (rl_glue) that serves many sessions and outlives its
// peers. Flags and environment in, a CoreServer out; the protocol lives in codec/relay and
// codec/net.
#include <boost/asio/io_context.hpp>
#include <boost/asio/signal_set.hpp>

#include <CLI/CLI.hpp>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "codec/net/core_server.h"
#include "tools/cli/command.h"

namespace rlbridge::cli {
namespace {

struct CoreFlags {
  std::optional<std::string> host;
  std::optional<int> port;
  int sessions = 0;
  double handshake_timeout_s = 5;
  double reply_timeout_s = 0;
  double idle_timeout_s = 0;
  std::string record_dir;
  std::uint32_t max_frame_bytes = wire::Limits{}.max_frame_bytes;
  std::uint32_t max_count = wire::Limits{}.max_count;
};

std::chrono::milliseconds Milliseconds(double seconds) {
  return std::chrono::milliseconds(static_cast<std::int64_t>(seconds * 1000.0));
}

// RLGLUE_PORT as the reference reads it (strtol; 0 or unparsable -> 4096), but a value that is
// not a port is reported instead of wrapping in a short.
std::optional<std::uint16_t> PortFromEnvironment() {
  const char* text = std::getenv("RLGLUE_PORT");
  if (!text || !*text) return std::nullopt;
  char* end = nullptr;
  const long value = std::strtol(text, &end, 10);
  if (value <= 0 || value > 65535) {
    std::cerr << "rlbridge core: RLGLUE_PORT='" << text << "' is not a port; using " << wire::kDefaultPort
              << " as the reference core does\n";
    return wire::kDefaultPort;
  }
  return static_cast<std::uint16_t>(value);
}

int RunCore(const CoreFlags& flags) {
  // stdout carries only the "listening" line that scripts wait for; the log goes to stderr.
  auto logger = spdlog::stderr_color_mt("core");
  logger->set_level(spdlog::get_level());
  spdlog::set_default_logger(logger);

  net::ServerOptions options;
  if (flags.host) {
    options.host = *flags.host;
  } else if (const char* host = std::getenv("RLGLUE_HOST"); host && *host) {
    options.host = host;
  }
  if (flags.port) {
    options.port = static_cast<std::uint16_t>(*flags.port);
  } else if (auto port = PortFromEnvironment()) {
    options.port = *port;
  }
  options.sessions = flags.sessions;
  options.handshake_timeout = Milliseconds(flags.handshake_timeout_s);
  options.reply_timeout = Milliseconds(flags.reply_timeout_s);
  options.idle_timeout = Milliseconds(flags.idle_timeout_s);
  options.record_dir = flags.record_dir;
  options.limits.max_frame_bytes = flags.max_frame_bytes;
  options.limits.max_count = flags.max_count;

  boost::asio::signal_set* signals_to_cancel = nullptr;
  options.on_finished = [&signals_to_cancel] {
    if (signals_to_cancel) signals_to_cancel->cancel();
  };

  std::unique_ptr<net::CoreServer> server;
  try {
    server = std::make_unique<net::CoreServer>(options);
  } catch (const std::exception& e) {
    std::cerr << "rlbridge core: " << e.what() << "; nothing was started (is another core on that port? --port 0 picks "
              << "a free one)\n";
    return 1;
  }

  boost::asio::signal_set signals(server->io_context(), SIGINT, SIGTERM);
  signals_to_cancel = &signals;
  signals.async_wait([&server](const boost::system::error_code& ec, int signal_number) {
    if (ec) return;
    spdlog::info("core: {} received; ending every session cleanly", signal_number == SIGINT ? "SIGINT" : "SIGTERM");
    server->Stop();
  });

  // The reference core's line, word for word: scripts wait for it (and read the port from it).
  std::printf("RL-Glue is listening for connections on port=%d\n", static_cast<int>(server->bound_port()));
  std::fflush(stdout);
  spdlog::info("core: listening on {}:{}{}", options.host, server->bound_port(),
               options.sessions > 0 ? " for " + std::to_string(options.sessions) + " session(s)" : std::string());

  server->Run();
  return 0;
}

void AddCoreCommand(CLI::App& root, int& exit_code) {
  auto flags = std::make_shared<CoreFlags>();
  CLI::App* command = root.add_subcommand(
      "core",
      "An RL-Glue 3 core (drop-in for rl_glue): relays experiment, agent and environment exactly as the "
      "reference does, serves many sessions at once and ends only the session of a faulty peer");
  command->add_option("--host", flags->host,
                      "address to listen on (default: RLGLUE_HOST, else 127.0.0.1; the reference binds all)");
  command->add_option("--port", flags->port, "port to listen on; 0 = any free port (default: RLGLUE_PORT, else 4096)")
      ->check(CLI::Range(0, 65535));
  command->add_option("--sessions", flags->sessions,
                      "exit after this many sessions (0 = serve until SIGINT/SIGTERM; 1 = like rl_glue)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  command->add_option("--handshake-timeout", flags->handshake_timeout_s,
                      "seconds a new connection may take to send its handshake (0 = no limit)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  command->add_option("--reply-timeout", flags->reply_timeout_s,
                      "seconds an agent or environment may take per reply before its session ends (0 = no limit)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  command->add_option("--idle-timeout", flags->idle_timeout_s,
                      "seconds a started session may wait for the experiment's next request (0 = no limit)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  command->add_option("--record", flags->record_dir,
                      "write each session's traffic to DIR as transcripts (<session>.connN-<role>.txt, "
                      "<session>.session.txt) in the format of shared/interop/traces");
  command->add_option("--max-frame-bytes", flags->max_frame_bytes, "largest frame payload accepted")
      ->capture_default_str();
  command->add_option("--max-count", flags->max_count,
                      "largest int/double/char count of one observation or action (the reference: 1000000)")
      ->capture_default_str();
  command->footer(
      "Sessions: a client whose handshake payload is 'session=<name>' joins the session of that name; any "
      "other payload (reference codecs send none) joins the oldest forming anonymous session that lacks its "
      "role, else starts a new one. A second agent or environment never replaces a live one: when named it is "
      "rejected (kRLTerm, closed), when anonymous it forms the next session.\n"
      "Faults (disconnect, deadline, unknown or mismatched code, cut frame, count over the limits) end only "
      "that session: agent and environment get kRLTerm, the experiment is closed, and a warning names the "
      "session, peer, role, address, message and reason.");
  command->callback([flags, &exit_code] { exit_code = RunCore(*flags); });
}

}  // namespace

RLBRIDGE_COMMAND(AddCoreCommand);

}  // namespace rlbridge::cli
