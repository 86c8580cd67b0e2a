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
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "codec/net/allow_list.h"
#include "codec/net/core_server.h"
#include "codec/net/session_board.h"
#include "tools/cli/command.h"
#include "tools/ui/session_feed.h"
#include "tools/ui/ui_server.h"

namespace rlbridge::cli {
namespace {

struct CoreFlags {
  std::optional<std::string> host;
  std::vector<int> ports;            // --port, repeatable
  std::vector<std::string> ranges;   // --ports FIRST-LAST, repeatable
  std::vector<std::string> allow;    // --allow NETWORK, repeatable
  int threads = 0;
  int sessions = 0;
  double handshake_timeout_s = 5;
  double reply_timeout_s = 0;
  double idle_timeout_s = 0;
  std::string record_dir;
  std::uint32_t max_frame_bytes = wire::Limits{}.max_frame_bytes;
  std::uint32_t max_count = wire::Limits{}.max_count;
  std::optional<int> ui_port;  // --ui PORT: the sessions as a web page (tools/ui)
};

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

// "4096-4111" (or one port "4096") -> its ports; nullopt when it is not such a range.
std::optional<std::vector<std::uint16_t>> ParsePortRange(const std::string& text) {
  const std::size_t dash = text.find('-');
  auto number = [](const std::string& part) -> std::optional<long> {
    if (part.empty() || part.find_first_not_of("0123456789") != std::string::npos || part.size() > 5) return std::nullopt;
    const long value = std::stol(part);
    if (value < 1 || value > 65535) return std::nullopt;
    return value;
  };
  const auto first = number(text.substr(0, dash));
  const auto last = dash == std::string::npos ? first : number(text.substr(dash + 1));
  if (!first || !last || *last < *first) return std::nullopt;
  std::vector<std::uint16_t> ports;
  for (long port = *first; port <= *last; ++port) ports.push_back(static_cast<std::uint16_t>(port));
  return ports;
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
  for (int port : flags.ports) options.ports.push_back(static_cast<std::uint16_t>(port));
  for (const std::string& range : flags.ranges) {
    const auto ports = ParsePortRange(range);
    if (!ports) {
      std::cerr << "rlbridge core: --ports " << range << ": expected FIRST-LAST, e.g. --ports 4096-4111 (1..65535, "
                << "FIRST <= LAST)\n";
      return 2;
    }
    options.ports.insert(options.ports.end(), ports->begin(), ports->end());
  }
  if (options.ports.empty()) {
    if (auto port = PortFromEnvironment()) options.port = *port;
  }
  try {
    net::RequireAllowListForBind("rlbridge core", options.host, !flags.allow.empty());
  } catch (const std::invalid_argument& e) {
    std::cerr << e.what() << "\n";  // it names the command
    return 2;
  }
  try {
    options.allow = net::AllowList::FromNetworks(flags.allow);
  } catch (const std::invalid_argument& e) {
    std::cerr << "rlbridge core: " << e.what() << "\n";
    return 2;
  }
  options.threads = flags.threads;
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

  // --ui: the sessions page on loopback; the core's listeners copy their counters to the board.
  std::optional<ui::SessionFeed> feed;
  std::optional<ui::UiServer> ui_server;
  if (flags.ui_port) {
    options.session_board = std::make_shared<net::SessionBoard>();
    feed.emplace(options.session_board);
    try {
      ui_server.emplace(ui::ServerOptions{.host = "127.0.0.1", .port = static_cast<std::uint16_t>(*flags.ui_port),
                                          .token = {}, .limits = {}},
                        *feed);
    } catch (const std::exception& e) {
      std::cerr << "rlbridge core: --ui " << *flags.ui_port << ": " << e.what() << "; nothing was started\n";
      return 1;
    }
  }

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

  // The reference core's line, word for word, once per port: scripts wait for it (and read the
  // port from it).
  const auto ports = server->bound_ports();
  for (std::uint16_t port : ports) std::printf("RL-Glue is listening for connections on port=%d\n", static_cast<int>(port));
  std::fflush(stdout);
  std::string where;
  for (std::uint16_t port : ports) where.append(where.empty() ? "" : ", ").append(options.host + ":" + std::to_string(port));
  spdlog::info("core: listening on {}{}; sources allowed: {}", where,
               options.sessions > 0 ? " for " + std::to_string(options.sessions) + " session(s)" +
                                          (ports.size() > 1 ? " on each port" : "")
                                    : std::string(),
               options.allow.ToString());

  std::thread ui_thread;
  if (ui_server) {
    std::printf("rlbridge ui: listening on %s\n", ui_server->Url().c_str());
    std::fflush(stdout);
    ui_thread = std::thread([&ui_server] { ui_server->Run(); });
  }
  server->Run();
  if (ui_server) {
    ui_server->Stop();
    ui_thread.join();
  }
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
  command
      ->add_option("--port", flags->ports,
                   "port to listen on, repeatable (each port its own sessions); 0 = any free port (default: "
                   "RLGLUE_PORT, else 4096)")
      ->check(CLI::Range(0, 65535))
      ->allow_extra_args(false);
  command->add_option("--ports", flags->ranges, "listen on every port of FIRST-LAST too, e.g. 4096-4111 (repeatable)")
      ->allow_extra_args(false);
  command->add_option("--sessions", flags->sessions,
                      "on each port, serve this many sessions; exit once every port has (0 = serve until "
                      "SIGINT/SIGTERM; 1 = like rl_glue)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  command->add_option("--threads", flags->threads,
                      "threads serving the ports (0 = the hardware threads); a port and its sessions stay on one "
                      "thread, so more threads than ports are not started")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  command->add_option("--allow", flags->allow,
                      "source network allowed to connect, repeatable (10.1.0.0/16, 192.168.1.7, fd00::/8); others are "
                      "closed at accept; default: loopback only; required to listen beyond loopback "
                      "(--allow 0.0.0.0/0 lets every IPv4 source in)")
      ->allow_extra_args(false);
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
                      "<session>.session.txt) in the format of shared/interop/traces, the decoded column in the codec's own "
                      "notation (as `rlbridge decode` prints it)");
  command->add_option("--max-frame-bytes", flags->max_frame_bytes, "largest frame payload accepted")
      ->capture_default_str();
  command->add_option("--max-count", flags->max_count,
                      "largest int/double/char count of one observation or action (the reference: 1000000)")
      ->capture_default_str();
  command->add_option("--ui", flags->ui_port,
                      "also serve a web page of the sessions (peers, steps, episodes, latency) on 127.0.0.1:PORT "
                      "(0 = any free port; prints 'rlbridge ui: listening on URL')")
      ->check(CLI::Range(0, 65535));
  command->footer(
      "Sessions: a client whose handshake payload is 'session=<name>' joins the session of that name; any "
      "other payload (reference codecs send none) joins the oldest forming anonymous session that lacks its "
      "role, else starts a new one. A second agent or environment never replaces a live one: when named it is "
      "rejected (kRLTerm, closed), when anonymous it forms the next session.\n"
      "Ports: each --port / --ports port is its own grouping scope (a session never mixes peers of two "
      "ports) and prints its own 'RL-Glue is listening for connections on port=N' line; run unmodified "
      "experiments side by side with one port each (RLGLUE_PORT). --sessions N counts per port.\n"
      "Named sessions (session=<name>, sent by rlbridge clients) keep a session to one's own peers; anonymous "
      "reference peers can only be kept apart by port and by --allow.\n"
      "Faults (disconnect, deadline, unknown or mismatched code, cut frame, count over the limits) end only "
      "that session: agent and environment get kRLTerm, the experiment is closed, and a warning names the "
      "session, peer, role, address, message and reason.");
  command->callback([flags, &exit_code] { exit_code = RunCore(*flags); });
}

}  // namespace

RLBRIDGE_COMMAND(AddCoreCommand);

}  // namespace rlbridge::cli
