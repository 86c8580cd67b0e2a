// Every RL-Glue 3 message as a type: one struct per (code, direction), grouped into one
// std::variant per stream. A request and its reply share a code on the wire (PROTOCOL.md §3);
// which struct a frame decodes to depends on the stream it arrives on.
//
// Streams, named from the component's side:
//   core -> agent        AgentRequest        agent -> core        AgentReply
//   core -> environment  EnvRequest          environment -> core  EnvReply
//   experiment -> core   ExperimentRequest   core -> experiment   ExperimentReply
// plus Connect, the first frame of every client.
#pragma once

#include <cstdint>
#include <string>
#include <variant>

#include "codec/wire/codes.h"
#include "codec/wire/types.h"

namespace rlbridge::wire {

// ---- Handshake (client -> core, first frame). The payload is read and discarded by the
// reference core; rlbridge clients may put a session name there (see codec/net).
struct Connect {
  std::int32_t connection_type = 0;  // 1, 2 or 3 for a valid client
  std::string payload;
  bool operator==(const Connect&) const = default;
};

// ---- kRLTerm, sent by the core to agent and environment at the end of a session.
struct Term {
  static constexpr Code kCode = Code::kRLTerm;
  bool operator==(const Term&) const = default;
};

// ---- core -> agent
struct AgentInit { static constexpr Code kCode = Code::kAgentInit; std::string task_spec; bool operator==(const AgentInit&) const = default; };
struct AgentStart { static constexpr Code kCode = Code::kAgentStart; AbstractType observation; bool operator==(const AgentStart&) const = default; };
struct AgentStep { static constexpr Code kCode = Code::kAgentStep; double reward = 0; AbstractType observation; bool operator==(const AgentStep&) const = default; };
struct AgentEnd { static constexpr Code kCode = Code::kAgentEnd; double reward = 0; bool operator==(const AgentEnd&) const = default; };
struct AgentCleanup { static constexpr Code kCode = Code::kAgentCleanup; bool operator==(const AgentCleanup&) const = default; };
struct AgentMessage { static constexpr Code kCode = Code::kAgentMessage; std::string text; bool operator==(const AgentMessage&) const = default; };
using AgentRequest = std::variant<AgentInit, AgentStart, AgentStep, AgentEnd, AgentCleanup, AgentMessage, Term>;

// ---- agent -> core
struct AgentInitDone { static constexpr Code kCode = Code::kAgentInit; bool operator==(const AgentInitDone&) const = default; };
struct AgentStartAction { static constexpr Code kCode = Code::kAgentStart; AbstractType action; bool operator==(const AgentStartAction&) const = default; };
struct AgentStepAction { static constexpr Code kCode = Code::kAgentStep; AbstractType action; bool operator==(const AgentStepAction&) const = default; };
struct AgentEndDone { static constexpr Code kCode = Code::kAgentEnd; bool operator==(const AgentEndDone&) const = default; };
struct AgentCleanupDone { static constexpr Code kCode = Code::kAgentCleanup; bool operator==(const AgentCleanupDone&) const = default; };
struct AgentMessageReply { static constexpr Code kCode = Code::kAgentMessage; std::string text; bool operator==(const AgentMessageReply&) const = default; };
// What a component sends back after kRLTerm (the C codec answers `35, 0`).
struct TermDone { static constexpr Code kCode = Code::kRLTerm; bool operator==(const TermDone&) const = default; };
using AgentReply = std::variant<AgentInitDone, AgentStartAction, AgentStepAction, AgentEndDone, AgentCleanupDone, AgentMessageReply, TermDone>;

// ---- core -> environment
struct EnvInit { static constexpr Code kCode = Code::kEnvInit; bool operator==(const EnvInit&) const = default; };
struct EnvStart { static constexpr Code kCode = Code::kEnvStart; bool operator==(const EnvStart&) const = default; };
struct EnvStep { static constexpr Code kCode = Code::kEnvStep; AbstractType action; bool operator==(const EnvStep&) const = default; };
struct EnvCleanup { static constexpr Code kCode = Code::kEnvCleanup; bool operator==(const EnvCleanup&) const = default; };
struct EnvMessage { static constexpr Code kCode = Code::kEnvMessage; std::string text; bool operator==(const EnvMessage&) const = default; };
using EnvRequest = std::variant<EnvInit, EnvStart, EnvStep, EnvCleanup, EnvMessage, Term>;

// ---- environment -> core
struct EnvInitTaskSpec { static constexpr Code kCode = Code::kEnvInit; std::string task_spec; bool operator==(const EnvInitTaskSpec&) const = default; };
struct EnvStartObservation { static constexpr Code kCode = Code::kEnvStart; AbstractType observation; bool operator==(const EnvStartObservation&) const = default; };
// reward_observation_terminal: i32 terminal | f64 reward | observation (PROTOCOL.md §7).
// terminal is kept as sent: the reference core treats only 1 as terminal but forwards any value.
struct EnvStepResult { static constexpr Code kCode = Code::kEnvStep; std::int32_t terminal = 0; double reward = 0; AbstractType observation; bool operator==(const EnvStepResult&) const = default; };
struct EnvCleanupDone { static constexpr Code kCode = Code::kEnvCleanup; bool operator==(const EnvCleanupDone&) const = default; };
struct EnvMessageReply { static constexpr Code kCode = Code::kEnvMessage; std::string text; bool operator==(const EnvMessageReply&) const = default; };
using EnvReply = std::variant<EnvInitTaskSpec, EnvStartObservation, EnvStepResult, EnvCleanupDone, EnvMessageReply, TermDone>;

// ---- experiment -> core
struct RLInit { static constexpr Code kCode = Code::kRLInit; bool operator==(const RLInit&) const = default; };
struct RLStart { static constexpr Code kCode = Code::kRLStart; bool operator==(const RLStart&) const = default; };
struct RLStep { static constexpr Code kCode = Code::kRLStep; bool operator==(const RLStep&) const = default; };
struct RLCleanup { static constexpr Code kCode = Code::kRLCleanup; bool operator==(const RLCleanup&) const = default; };
struct RLReturn { static constexpr Code kCode = Code::kRLReturn; bool operator==(const RLReturn&) const = default; };
struct RLNumSteps { static constexpr Code kCode = Code::kRLNumSteps; bool operator==(const RLNumSteps&) const = default; };
struct RLNumEpisodes { static constexpr Code kCode = Code::kRLNumEpisodes; bool operator==(const RLNumEpisodes&) const = default; };
// max_steps 0 = no limit; n = at most n-1 env steps (PROTOCOL.md §6).
struct RLEpisode { static constexpr Code kCode = Code::kRLEpisode; std::uint32_t max_steps = 0; bool operator==(const RLEpisode&) const = default; };
struct RLAgentMessage { static constexpr Code kCode = Code::kRLAgentMessage; std::string text; bool operator==(const RLAgentMessage&) const = default; };
struct RLEnvMessage { static constexpr Code kCode = Code::kRLEnvMessage; std::string text; bool operator==(const RLEnvMessage&) const = default; };
// The reference core ignores kRLTerm's payload; we keep it so a re-encode is byte-identical.
struct RLTerm { static constexpr Code kCode = Code::kRLTerm; std::string payload; bool operator==(const RLTerm&) const = default; };
struct RLEnvStart { static constexpr Code kCode = Code::kRLEnvStart; bool operator==(const RLEnvStart&) const = default; };
struct RLEnvStep { static constexpr Code kCode = Code::kRLEnvStep; AbstractType action; bool operator==(const RLEnvStep&) const = default; };
struct RLAgentStart { static constexpr Code kCode = Code::kRLAgentStart; AbstractType observation; bool operator==(const RLAgentStart&) const = default; };
struct RLAgentStep { static constexpr Code kCode = Code::kRLAgentStep; double reward = 0; AbstractType observation; bool operator==(const RLAgentStep&) const = default; };
struct RLAgentEnd { static constexpr Code kCode = Code::kRLAgentEnd; double reward = 0; bool operator==(const RLAgentEnd&) const = default; };
using ExperimentRequest = std::variant<RLInit, RLStart, RLStep, RLCleanup, RLReturn, RLNumSteps, RLNumEpisodes, RLEpisode,
                                       RLAgentMessage, RLEnvMessage, RLTerm, RLEnvStart, RLEnvStep, RLAgentStart,
                                       RLAgentStep, RLAgentEnd>;

// ---- core -> experiment
struct RLInitReply { static constexpr Code kCode = Code::kRLInit; std::string task_spec; bool operator==(const RLInitReply&) const = default; };
struct RLStartReply { static constexpr Code kCode = Code::kRLStart; AbstractType observation; AbstractType action; bool operator==(const RLStartReply&) const = default; };
// reward_observation_action_terminal: i32 terminal | f64 reward | observation | action.
struct RLStepReply { static constexpr Code kCode = Code::kRLStep; std::int32_t terminal = 0; double reward = 0; AbstractType observation; AbstractType action; bool operator==(const RLStepReply&) const = default; };
struct RLCleanupReply { static constexpr Code kCode = Code::kRLCleanup; bool operator==(const RLCleanupReply&) const = default; };
struct RLReturnReply { static constexpr Code kCode = Code::kRLReturn; double total_reward = 0; bool operator==(const RLReturnReply&) const = default; };
struct RLNumStepsReply { static constexpr Code kCode = Code::kRLNumSteps; std::int32_t num_steps = 0; bool operator==(const RLNumStepsReply&) const = default; };
struct RLNumEpisodesReply { static constexpr Code kCode = Code::kRLNumEpisodes; std::int32_t num_episodes = 0; bool operator==(const RLNumEpisodesReply&) const = default; };
struct RLEpisodeReply { static constexpr Code kCode = Code::kRLEpisode; std::int32_t terminal = 0; bool operator==(const RLEpisodeReply&) const = default; };
struct RLAgentMessageReply { static constexpr Code kCode = Code::kRLAgentMessage; std::string text; bool operator==(const RLAgentMessageReply&) const = default; };
struct RLEnvMessageReply { static constexpr Code kCode = Code::kRLEnvMessage; std::string text; bool operator==(const RLEnvMessageReply&) const = default; };
struct RLTermReply { static constexpr Code kCode = Code::kRLTerm; bool operator==(const RLTermReply&) const = default; };
struct RLEnvStartReply { static constexpr Code kCode = Code::kRLEnvStart; AbstractType observation; bool operator==(const RLEnvStartReply&) const = default; };
struct RLEnvStepReply { static constexpr Code kCode = Code::kRLEnvStep; std::int32_t terminal = 0; double reward = 0; AbstractType observation; bool operator==(const RLEnvStepReply&) const = default; };
struct RLAgentStartReply { static constexpr Code kCode = Code::kRLAgentStart; AbstractType action; bool operator==(const RLAgentStartReply&) const = default; };
struct RLAgentStepReply { static constexpr Code kCode = Code::kRLAgentStep; AbstractType action; bool operator==(const RLAgentStepReply&) const = default; };
struct RLAgentEndReply { static constexpr Code kCode = Code::kRLAgentEnd; bool operator==(const RLAgentEndReply&) const = default; };
using ExperimentReply = std::variant<RLInitReply, RLStartReply, RLStepReply, RLCleanupReply, RLReturnReply, RLNumStepsReply,
                                     RLNumEpisodesReply, RLEpisodeReply, RLAgentMessageReply, RLEnvMessageReply, RLTermReply,
                                     RLEnvStartReply, RLEnvStepReply, RLAgentStartReply, RLAgentStepReply, RLAgentEndReply>;

}  // namespace rlbridge::wire
