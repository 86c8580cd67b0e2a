// `rlbridge check agent|environment|experiment`: plays the core toward one RL-Glue component of
// any language and prints a table of conformance checks (proxies/conformance/battery.h). This file
// reads flags, listens, prints; the batteries are in proxies/conformance.
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "codec/net/allow_list.h"
#include "proxies/conformance/battery.h"
#include "proxies/conformance/probe_link.h"
#include "proxies/conformance/report.h"
#include "tools/cli/command.h"

namespace rlbridge::cli {
namespace {

constexpr const char* kCheckFooter = R"(Start the checker, then point the component under test at the printed port, e.g.
  rlbridge check agent --port 4096 &  RLGLUE_PORT=4096 ./my_agent
--host/--port: the address of the RL-Glue core, as RLGLUE_HOST/RLGLUE_PORT are for the reference programs;
  the checker plays the core, so it listens there (commands that are clients of a core connect there).
Who may connect: loopback sources only, unless --allow NETWORK (repeatable) says otherwise; other sources
  are refused with a log line, and listening beyond loopback (--host 0.0.0.0) needs --allow. A connection
  that closes or sends no RL-Glue handshake (a port probe) is logged and skipped until --accept-timeout.
Exit codes: 0 every check passed (or was skipped), 1 a check failed, 2 bad input (e.g. the port is taken).)";

struct CheckFlags {
  std::string role;
  // The checker is a test tool: it listens on loopback unless told otherwise, rather than copy the
  // reference core's all-interfaces bind (PROTOCOL.md §4).
  std::string host = "127.0.0.1";
  std::uint16_t port = 4096;
  std::vector<std::string> allow;
  double accept_timeout_seconds = 60;
  double reply_timeout_seconds = 10;
  std::string task_spec{conformance::kDefaultAgentTaskSpec};
  std::uint32_t max_steps = 1000;
  bool json = false;
  bool widen_extremes = false;
};

int RunCheck(const CheckFlags& flags) {
  conformance::BatteryOptions options;
  options.accept_timeout = Milliseconds(flags.accept_timeout_seconds);
  options.reply_timeout = Milliseconds(flags.reply_timeout_seconds);
  options.agent_task_spec = flags.task_spec;
  options.max_env_steps = flags.max_steps;
  options.widen_extremes = flags.widen_extremes;
  conformance::ProbeLink link;
  std::uint16_t port = 0;
  try {
    if (flags.role == "agent") conformance::ValidateAgentTaskSpec(flags.task_spec);
    net::RequireAllowListForBind("rlbridge check", flags.host, !flags.allow.empty());
    port = link.Listen(flags.host, flags.port, net::AllowList::FromNetworks(flags.allow));
  } catch (const std::exception& error) {
    std::cerr << "rlbridge check " << flags.role << ": " << error.what() << '\n';
    return kExitBadInput;
  }
  // Tests and scripts read the port from this line, so it is printed and flushed before anything waits.
  std::fprintf(stderr, "rlbridge check listening on %s:%u for an %s\n", flags.host.c_str(), static_cast<unsigned>(port),
               flags.role.c_str());
  std::fflush(stderr);

  const conformance::Report report = flags.role == "agent"         ? conformance::RunAgentBattery(link, options)
                                     : flags.role == "environment" ? conformance::RunEnvironmentBattery(link, options)
                                                                   : conformance::RunExperimentBattery(link, options);
  std::cout << (flags.json ? conformance::FormatJson(report) : conformance::FormatTable(report)) << std::flush;
  return report.HasFailure() ? kExitFailed : 0;
}

void AddCheckCommand(CLI::App& root, int& exit_code) {
  auto flags = std::make_shared<CheckFlags>();
  CLI::App* command = root.add_subcommand(
      "check", "Play the RL-Glue core toward one agent, environment or experiment program and run a battery of "
               "conformance checks");
  command->footer(kCheckFooter);
  command->add_option("role", flags->role, "what to check: agent, environment or experiment")
      ->required()
      ->check(CLI::IsMember({"agent", "environment", "experiment"}));
  command->add_option("--host", flags->host, "the core's address, where the checker listens (a local address)")
      ->capture_default_str();
  command->add_option("--port", flags->port, "the core's port, where the checker listens (0 = a free one, printed)")
      ->capture_default_str();
  command->add_option("--allow", flags->allow,
                      "source network that may connect, repeatable (10.1.0.0/16, 192.168.1.7, ::1); default: loopback only");
  command->add_option("--accept-timeout", flags->accept_timeout_seconds,
                      "seconds to wait for the component to connect and send its handshake")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  command->add_option("--reply-timeout", flags->reply_timeout_seconds,
                      "seconds each reply may take (experiment: how long it may be silent between requests)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  command->add_option("--task-spec", flags->task_spec,
                      "agent: the Task Spec 3.0 sent at agent_init (default: int and double observations, one int "
                      "action); every observation sent agrees with it");
  command->add_option("--max-steps", flags->max_steps, "environment: env_step calls to look for a terminal state")
      ->capture_default_str()
      ->check(CLI::Range(1u, 10'000'000u));
  command->add_flag("--json", flags->json, "print the table as JSON");
  command->add_flag("--widen-extremes", flags->widen_extremes, "agent: extreme values beyond the task spec (int32 limits, infinities, nan) instead of its bounds");
  command->callback([flags, &exit_code] { exit_code = RunCheck(*flags); });
}

}  // namespace

RLBRIDGE_COMMAND(AddCheckCommand);

}  // namespace rlbridge::cli
