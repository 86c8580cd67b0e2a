// `rlbridge serve-agent NAME` and `rlbridge serve-env NAME`: a registered native agent or
// environment as an RL-Glue client of any core (ours or the reference rl_glue), for one session
// like the reference codecs, or session after session with --forever. The adapters are
// proxies/serve_agent.h and proxies/serve_environment.h; this file only reads flags and prints.
#include <cstdint>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include "codec/client/agent_client.h"
#include "codec/client/environment_client.h"
#include "codec/client/errors.h"
#include "core/parameter.h"
#include "proxies/serve_agent.h"
#include "proxies/serve_environment.h"
#include "tools/cli/command.h"
#include "tools/cli/connection_flags.h"
#include "tools/cli/parameter_flags.h"
#include "tools/cli/plugins.h"

namespace rlbridge::cli {
namespace {

constexpr int kExitSessionFailed = 1;

constexpr const char* kServeFooter = R"(Parameters of the component: --NAME VALUE or --ROOT.NAME VALUE (ROOT: agent for serve-agent, env
  for serve-env), also as NAME=VALUE; `rlbridge list` shows them. Give NAME before the parameters.

Problem types (--problem-type): int-int, double-int, double-double. serve-agent builds the agent at
  agent_init for the type the task spec describes; serve-env needs it when the name exists for several.

Control messages (agent_message / env_message, README "Control messages"): "rlbridge/1 hello",
  "rlbridge/1 freeze-learning", "rlbridge/1 unfreeze-learning", "rlbridge/1 seed N"; others get "".

--host/--port: the address of the RL-Glue core, as RLGLUE_HOST/RLGLUE_PORT are for the reference programs;
  this command is a client of the core, so it connects there (`core` and `check` listen there).

Exit codes: 0 the session(s) ended with kRLTerm, 1 no core or a failed session, 2 bad input.)";

struct ServeFlags {
  std::string name;
  std::string problem_type;
  std::uint64_t seed = 0;
  bool forever = false;
  ConnectionFlags connection;
  std::vector<std::string> plugins;
};

std::optional<ProblemType> OptionalProblemType(const std::string& flag_name) {
  if (flag_name.empty()) return std::nullopt;
  return ParseProblemType(flag_name);
}

// `--epsilon 0.1` means `--agent.epsilon 0.1` here: a served command has one component, so the root
// may be left out. Other roots name something this command does not have.
proxies::ParameterValues ComponentParameters(const CLI::App& command, std::string_view root) {
  const std::string own_root = std::string(root) + ".";
  std::vector<std::string> extras;
  for (const std::string& argument : command.remaining()) {
    if (!argument.starts_with("--")) {
      extras.push_back(argument);
      continue;
    }
    const std::string flag = argument.substr(2, argument.find('=') - 2);
    const bool rooted = flag.starts_with(own_root) || (root == "env" && flag.starts_with("environment."));
    for (std::string_view other : {"agent.", "env.", "environment.", "experiment."}) {
      if (!rooted && flag.starts_with(other))
        throw std::invalid_argument(argument + ": this command serves one " +
                                    (root == "agent" ? "agent" : "environment") + "; give its parameters as --NAME VALUE or --" +
                                    own_root + "NAME VALUE");
    }
    extras.push_back(rooted ? argument : "--" + own_root + argument.substr(2));
  }
  std::vector<std::string> option_names;
  for (const CLI::Option* option : command.get_options())
    for (const auto& name : option->get_lnames()) option_names.push_back("--" + name);

  proxies::ParameterValues parameters;
  for (auto& [path, value] : ParseParameterFlags(extras, option_names))
    parameters.emplace_back(path.substr(path.find('.') + 1), std::move(value));
  return parameters;
}

// Runs sessions until one fails (or, with --forever, until the core is gone); `serve_one` runs one.
template <class ServeOne>
int ServeSessions(const char* command_name, const std::string& what, const client::ConnectionOptions& options,
                  bool forever, ServeOne&& serve_one) {
  for (int session = 1;; ++session) {
    spdlog::info("{}: serving {} to the core at {}{}{}", command_name, what, options.Endpoint(),
                 options.session.empty() ? "" : ", session '" + options.session + "'",
                 forever ? " (session " + std::to_string(session) + ", --forever)" : "");
    try {
      serve_one();
      spdlog::info("{}: session {} ended (kRLTerm)", command_name, session);
    } catch (const client::ClientError& error) {
      if (error.kind() == client::ErrorKind::kConnectFailed) {
        std::cerr << "rlbridge " << command_name << ": cannot reach an RL-Glue core at " << options.Endpoint() << ": "
                  << error.what() << "\n";
        return kExitSessionFailed;
      }
      std::cerr << "rlbridge " << command_name << ": session " << session << " failed: " << error.what() << "\n";
      if (!forever) return kExitSessionFailed;
    } catch (const std::exception& error) {  // a refusal (task spec mismatch) or a component error
      std::cerr << "rlbridge " << command_name << ": session " << session << ": " << error.what()
                << "; connection closed\n";
      if (!forever) return kExitSessionFailed;
    }
    if (!forever) return 0;
  }
}

int ServeAgent(const ServeFlags& flags, const CLI::App& command) {
  proxies::ServeAgentOptions options;
  client::ConnectionOptions connection;
  try {
    LoadPlugins(flags.plugins);
    options = {flags.name, OptionalProblemType(flags.problem_type), ComponentParameters(command, "agent"), flags.seed};
    connection = ConnectionOptionsFrom(flags.connection);
    proxies::AgentServer check(options);  // unknown names and bad parameters fail before connecting
  } catch (const std::exception& error) {
    std::cerr << "rlbridge serve-agent: " << error.what() << "\n";
    return kExitBadInput;
  }
  return ServeSessions("serve-agent", "agent '" + flags.name + "'", connection, flags.forever, [&] {
    proxies::AgentServer server(options);  // a fresh agent for every session
    client::RunAgent(server, connection);
  });
}

int ServeEnvironment(const ServeFlags& flags, const CLI::App& command) {
  proxies::ServeEnvironmentOptions options;
  client::ConnectionOptions connection;
  try {
    LoadPlugins(flags.plugins);
    options = {flags.name, OptionalProblemType(flags.problem_type), ComponentParameters(command, "env"), flags.seed};
    connection = ConnectionOptionsFrom(flags.connection);
    proxies::MakeServedEnvironment(options);
  } catch (const std::exception& error) {
    std::cerr << "rlbridge serve-env: " << error.what() << "\n";
    return kExitBadInput;
  }
  return ServeSessions("serve-env", "environment '" + flags.name + "'", connection, flags.forever, [&] {
    std::unique_ptr<proxies::ServedEnvironmentHandler> environment = proxies::MakeServedEnvironment(options);
    client::RunEnvironment(*environment, connection);
  });
}

CLI::App* AddServeCommand(CLI::App& root, const char* name, const char* description, ServeFlags& flags) {
  CLI::App* command = root.add_subcommand(name, description);
  command->allow_extras();  // the component's parameters
  command->footer(std::string(kServeFooter) + "\n\n" + kPluginFooter);
  command->add_option("NAME", flags.name, "registered name (`rlbridge list`)")->required();
  command->add_option("--problem-type", flags.problem_type, "int-int, double-int or double-double");
  command->add_option("--seed", flags.seed, "master seed of the component's random stream (default 0)");
  command->add_flag("--forever", flags.forever, "serve session after session instead of one");
  AddConnectionFlags(*command, flags.connection);
  AddPluginFlag(*command, flags.plugins);
  return command;
}

void AddServeCommands(CLI::App& root, int& exit_code) {
  auto agent_flags = std::make_shared<ServeFlags>();
  CLI::App* agent = AddServeCommand(root, "serve-agent", "serve a native agent to an RL-Glue core", *agent_flags);
  agent->callback([agent_flags, agent, &exit_code] { exit_code = ServeAgent(*agent_flags, *agent); });

  auto env_flags = std::make_shared<ServeFlags>();
  CLI::App* env = AddServeCommand(root, "serve-env", "serve a native environment to an RL-Glue core", *env_flags);
  env->callback([env_flags, env, &exit_code] { exit_code = ServeEnvironment(*env_flags, *env); });
}

}  // namespace
}  // namespace rlbridge::cli

RLBRIDGE_COMMAND(rlbridge::cli::AddServeCommands);
