// `rlbridge ui`: the experiment window as a web page (issue 10). Flags in, an ExperimentManager
// behind a UiServer out; the HTTP/WebSocket API is tools/ui/API.md.
#include <arpa/inet.h>
#include <ifaddrs.h>
#include <net/if.h>
#include <netinet/in.h>
#include <unistd.h>

#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "core/version.h"
#include "tools/cli/build_commit.h"
#include "tools/cli/command.h"
#include "tools/cli/output_folder.h"
#include "tools/cli/plugins.h"
#include "tools/cli/stderr_log.h"
#include "tools/ui/experiment_api.h"
#include "tools/ui/experiment_manager.h"
#include "tools/ui/frame_renderer.h"
#include "tools/ui/ui_server.h"

namespace rlbridge::cli {
namespace {

// The machine's own addresses other than loopback (IPv4, and IPv6 for `::`): where a server bound
// to every address can be opened from other machines.
std::vector<std::string> NetworkAddresses(bool with_ipv6) {
  std::vector<std::string> addresses;
  ifaddrs* list = nullptr;
  if (getifaddrs(&list) != 0) return addresses;
  for (const ifaddrs* entry = list; entry != nullptr; entry = entry->ifa_next) {
    if (entry->ifa_addr == nullptr || (entry->ifa_flags & IFF_UP) == 0 || (entry->ifa_flags & IFF_LOOPBACK) != 0) continue;
    char text[INET6_ADDRSTRLEN] = {};
    if (entry->ifa_addr->sa_family == AF_INET) {
      inet_ntop(AF_INET, &reinterpret_cast<const sockaddr_in*>(entry->ifa_addr)->sin_addr, text, sizeof text);
      addresses.push_back(text);
    } else if (with_ipv6 && entry->ifa_addr->sa_family == AF_INET6) {
      const auto* v6 = reinterpret_cast<const sockaddr_in6*>(entry->ifa_addr);
      if (IN6_IS_ADDR_LINKLOCAL(&v6->sin6_addr)) continue;  // needs a %interface a browser rarely takes
      inet_ntop(AF_INET6, &v6->sin6_addr, text, sizeof text);
      addresses.push_back("[" + std::string(text) + "]");
    }
  }
  freeifaddrs(list);
  return addresses;
}

// The listening line's URL: for a server bound to every address (0.0.0.0, ::), which no browser can
// open, the machine's first network address instead, and every one logged with a warning.
std::string ListeningUrl(const ui::UiServer& server, const std::string& host) {
  std::string url = server.Url();
  if (host != "0.0.0.0" && host != "::") return url;
  const std::string bound = host == "::" ? "[::]" : host;
  const std::vector<std::string> addresses = NetworkAddresses(host == "::");
  const auto with = [&](const std::string& address) {
    std::string replaced = url;
    replaced.replace(replaced.find(bound), bound.size(), address);
    return replaced;
  };
  std::string all;
  for (const std::string& address : addresses) all += " " + with(address);
  StderrLog().warn("rlbridge ui: --host {} listens on every address of this machine: anyone on the network who has "
                   "the token can run experiments here; open{}",
                   host, all.empty() ? " http://127.0.0.1:" + std::to_string(server.port()) + "/ (no network address found)" : all);
  return with(addresses.empty() ? "127.0.0.1" : addresses.front());
}


struct UiFlags {
  std::string host = "127.0.0.1";
  int port = 8080;
  std::vector<std::string> plugins;
  OutputFlags output;
};

int RunUi(const UiFlags& flags) {
  try {
    LoadPlugins(flags.plugins);  // before the component lists are built, so the page offers them too
  } catch (const std::exception& e) {
    std::cerr << "rlbridge ui: " << e.what() << "\n";
    return kExitBadInput;
  }
  const std::filesystem::path out = flags.output.out.empty() ? DefaultOutputPath("ui") : std::filesystem::path(flags.output.out);
  // Declared before the server so the server (and its references to the manager) goes first.
  char host[256] = {};
  gethostname(host, sizeof host - 1);
  ui::ExperimentManager manager(out, flags.output.overwrite, {}, ui::PresenterFrameRenderers(), {},
                                {RLBRIDGE_VERSION, RLBRIDGE_GIT_COMMIT, host});
  ui::ExperimentApi api(manager, ui::HasPresenter);
  std::optional<ui::UiServer> server;
  try {
    server.emplace(ui::ServerOptions{.host = flags.host, .port = static_cast<std::uint16_t>(flags.port), .token = {}, .limits = {}}, api);
  } catch (const std::exception& e) {
    std::cerr << "rlbridge ui: " << e.what() << "\n";
    return kExitBadInput;
  }
  StderrLog().info("rlbridge ui: experiments write their reports to {}/ID/", out.string());
  std::cout << "rlbridge ui: listening on " << ListeningUrl(*server, flags.host) << std::endl;
  server->Run(/*handle_signals=*/true);
  return 0;
}

void AddUiCommand(CLI::App& root, int& exit_code) {
  auto flags = std::make_shared<UiFlags>();
  CLI::App* command = root.add_subcommand("ui", "serve the experiment window as a web page (API: tools/ui/API.md)");
  command->footer(
      "Open the printed URL in a browser: pick an environment and an agent, set parameters, start experiments\n"
      "side by side, watch their curves and drawings, change parameters while they run, present the policy,\n"
      "stop them and download their CSV. Each experiment writes episodes.csv (rlbridge run's default report)\n"
      "into OUT/ID/; OUT is --out or a fresh runs/ui-YYYYmmdd-HHMMSS/.\n"
      "A --host other than loopback requires the access token printed in the URL on every request.\n"
      "Ctrl-C or SIGTERM stops every experiment between two steps (their report rows stay whole) and exits.\n\n" +
      std::string(kPluginFooter));
  command->add_option("--host", flags->host, "address to listen on (default 127.0.0.1; others need the token)");
  command->add_option("--port", flags->port, "port to listen on; 0 = any free port (default 8080)")
      ->check(CLI::Range(0, 65535));
  AddOutputFlags(*command, flags->output);
  AddPluginFlag(*command, flags->plugins);
  command->callback([flags, &exit_code] { exit_code = RunUi(*flags); });
}

}  // namespace
}  // namespace rlbridge::cli

RLBRIDGE_COMMAND(rlbridge::cli::AddUiCommand);
