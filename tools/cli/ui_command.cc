// `rlbridge ui`: the experiment window as a web page (issue 10). Flags in, an ExperimentManager
// behind a UiServer out; the HTTP/WebSocket API is tools/ui/API.md.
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

constexpr int kExitBadInput = 2;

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
  std::cout << "rlbridge ui: listening on " << server->Url() << std::endl;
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
