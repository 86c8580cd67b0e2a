// The three conformance batteries of `rlbridge check`. Each plays the core toward one component
// on a ProbeLink that is already listening, waits for the component to connect, runs its checks
// in one session and returns the report. None throws for anything the component does: what it
// does is the report.
//
// How the agent and environment batteries score a dropped connection (the same in both):
//  * Nominal checks send only what the task spec allows, the spec the environment declared or
//    the one the agent was given (--task-spec): init, start, steps, end, cleanup, messages, and
//    the extreme values, which are the spec's own bounds. The component owes an answer, so a
//    close, a silence or a wrong reply is FAIL.
//  * Probes go beyond that spec: for an environment, actions outside its ACTIONS (extreme values,
//    600 KB, empty: what the reference core sends on RL_step before RL_start); for an agent, an
//    agent_init with another spec (600 KB and empty observations, and the extremes widened to
//    the int32 and double limits under --widen-extremes). RL-Glue has no error reply, so closing
//    the connection is how a component refuses one: REFUSED, not a failure. A wrong reply, bytes
//    that do not decode, or a silence still FAIL.
//  * The probes run after every nominal check, the least destructive first (the empty action or
//    observation last), so a refusal costs only the probes after it and the kRLTerm checks, which
//    are then SKIP with the reason.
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
  // Agent battery: send the int32 limits, infinities and NaN as extreme values (probes, with an
  // agent_init whose spec is widened to hold them but NaN) instead of the spec's own bounds.
  bool widen_extremes = false;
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
