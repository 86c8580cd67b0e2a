// The three conformance batteries of `rlbridge check`. Each plays the core toward one component
// on a ProbeLink that is already listening, waits for the component to connect, runs its checks
// in one session and returns the report. None throws for anything the component does: what it
// does is the report.
//
//   ProbeLink link;
//   const std::uint16_t port = link.Listen("127.0.0.1", 0);
//   Report report = RunAgentBattery(link, BatteryOptions{});
//   std::cout << FormatTable(report);
#pragma once

#include <chrono>
#include <cstdint>
#include <string>
#include <string_view>

#include "proxies/conformance/probe_link.h"
#include "proxies/conformance/probe_values.h"
#include "proxies/conformance/report.h"

namespace rlbridge::conformance {

struct BatteryOptions {
  // How long to wait for the component to connect and send its handshake.
  std::chrono::milliseconds accept_timeout{60'000};
  // How long each reply may take (for an experiment: how long it may be silent between requests),
  // so a hung component fails a check instead of hanging the checker.
  std::chrono::milliseconds reply_timeout{10'000};
  // Agent battery: the task spec of agent_init; every observation sent agrees with it.
  std::string agent_task_spec{kDefaultAgentTaskSpec};
  // Environment battery: at most this many env_step calls looking for a terminal state.
  std::uint32_t max_env_steps = 1000;
};

// Throws std::invalid_argument saying why when `text` cannot serve as the agent battery's task
// spec (it must parse as Task Spec 3.0, so observations and action ranges are known).
void ValidateAgentTaskSpec(std::string_view text);

Report RunAgentBattery(ProbeLink& link, const BatteryOptions& options);
Report RunEnvironmentBattery(ProbeLink& link, const BatteryOptions& options);
Report RunExperimentBattery(ProbeLink& link, const BatteryOptions& options);

}  // namespace rlbridge::conformance
