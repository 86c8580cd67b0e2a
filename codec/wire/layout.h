// The payload layout of every message, written once and walked by every consumer: the parser
// reads each field, the encoder measures then writes it, the formatter prints it. A layout is
// therefore symmetric by construction: what Parse accepts, Encode reproduces byte for byte.
//
// A sink S provides, for a field called `name`:
//   Int32(name, i32&)  UInt32(name, u32&)  Double(name, f64&)       4 / 4 / 8 bytes, big-endian
//   String(name, std::string&)    u32 length + bytes, no NUL (PROTOCOL.md §3)
//   Abstract(name, AbstractType&) u32 numInts, numDoubles, numChars, then the three arrays
//   Raw(name, std::string&)       every remaining payload byte (handshake, kRLTerm payload)
// Read sinks take mutable references; write sinks take const ones (or views).
// Internal to codec/wire: not part of the public API.
#pragma once

#include <concepts>
#include <string_view>
#include <type_traits>

#include "codec/wire/messages.h"

namespace rlbridge::wire::detail {

// M is T or const T: lets one layout serve readers (mutable) and writers (const).
template <class M, class T>
concept Is = std::same_as<std::remove_const_t<M>, T>;

// The struct's name as the formatter prints it ("AgentStep").
template <class M>
inline constexpr std::string_view kMessageName = {};

#define RLBRIDGE_WIRE_LAYOUT(Type, ...)                                  \
  template <>                                                            \
  inline constexpr std::string_view kMessageName<Type> = #Type;          \
  template <class S, Is<Type> M>                                         \
  void Layout([[maybe_unused]] S& s, [[maybe_unused]] M& m) { __VA_ARGS__ }

// kRLTerm and the replies to it.
RLBRIDGE_WIRE_LAYOUT(Term)
RLBRIDGE_WIRE_LAYOUT(TermDone)

// core -> agent
RLBRIDGE_WIRE_LAYOUT(AgentInit, s.String("task_spec", m.task_spec);)
RLBRIDGE_WIRE_LAYOUT(AgentStart, s.Abstract("observation", m.observation);)
RLBRIDGE_WIRE_LAYOUT(AgentStep, s.Double("reward", m.reward); s.Abstract("observation", m.observation);)
RLBRIDGE_WIRE_LAYOUT(AgentEnd, s.Double("reward", m.reward);)
RLBRIDGE_WIRE_LAYOUT(AgentCleanup)
RLBRIDGE_WIRE_LAYOUT(AgentMessage, s.String("text", m.text);)

// agent -> core
RLBRIDGE_WIRE_LAYOUT(AgentInitDone)
RLBRIDGE_WIRE_LAYOUT(AgentStartAction, s.Abstract("action", m.action);)
RLBRIDGE_WIRE_LAYOUT(AgentStepAction, s.Abstract("action", m.action);)
RLBRIDGE_WIRE_LAYOUT(AgentEndDone)
RLBRIDGE_WIRE_LAYOUT(AgentCleanupDone)
RLBRIDGE_WIRE_LAYOUT(AgentMessageReply, s.String("text", m.text);)

// core -> environment
RLBRIDGE_WIRE_LAYOUT(EnvInit)
RLBRIDGE_WIRE_LAYOUT(EnvStart)
RLBRIDGE_WIRE_LAYOUT(EnvStep, s.Abstract("action", m.action);)
RLBRIDGE_WIRE_LAYOUT(EnvCleanup)
RLBRIDGE_WIRE_LAYOUT(EnvMessage, s.String("text", m.text);)

// environment -> core
RLBRIDGE_WIRE_LAYOUT(EnvInitTaskSpec, s.String("task_spec", m.task_spec);)
RLBRIDGE_WIRE_LAYOUT(EnvStartObservation, s.Abstract("observation", m.observation);)
RLBRIDGE_WIRE_LAYOUT(EnvStepResult, s.Int32("terminal", m.terminal); s.Double("reward", m.reward);
                     s.Abstract("observation", m.observation);)
RLBRIDGE_WIRE_LAYOUT(EnvCleanupDone)
RLBRIDGE_WIRE_LAYOUT(EnvMessageReply, s.String("text", m.text);)

// experiment -> core
RLBRIDGE_WIRE_LAYOUT(RLInit)
RLBRIDGE_WIRE_LAYOUT(RLStart)
RLBRIDGE_WIRE_LAYOUT(RLStep)
RLBRIDGE_WIRE_LAYOUT(RLCleanup)
RLBRIDGE_WIRE_LAYOUT(RLReturn)
RLBRIDGE_WIRE_LAYOUT(RLNumSteps)
RLBRIDGE_WIRE_LAYOUT(RLNumEpisodes)
RLBRIDGE_WIRE_LAYOUT(RLEpisode, s.UInt32("max_steps", m.max_steps);)
RLBRIDGE_WIRE_LAYOUT(RLAgentMessage, s.String("text", m.text);)
RLBRIDGE_WIRE_LAYOUT(RLEnvMessage, s.String("text", m.text);)
RLBRIDGE_WIRE_LAYOUT(RLTerm, s.Raw("payload", m.payload);)
RLBRIDGE_WIRE_LAYOUT(RLEnvStart)
RLBRIDGE_WIRE_LAYOUT(RLEnvStep, s.Abstract("action", m.action);)
RLBRIDGE_WIRE_LAYOUT(RLAgentStart, s.Abstract("observation", m.observation);)
RLBRIDGE_WIRE_LAYOUT(RLAgentStep, s.Double("reward", m.reward); s.Abstract("observation", m.observation);)
RLBRIDGE_WIRE_LAYOUT(RLAgentEnd, s.Double("reward", m.reward);)

// core -> experiment
RLBRIDGE_WIRE_LAYOUT(RLInitReply, s.String("task_spec", m.task_spec);)
RLBRIDGE_WIRE_LAYOUT(RLStartReply, s.Abstract("observation", m.observation); s.Abstract("action", m.action);)
RLBRIDGE_WIRE_LAYOUT(RLStepReply, s.Int32("terminal", m.terminal); s.Double("reward", m.reward);
                     s.Abstract("observation", m.observation); s.Abstract("action", m.action);)
RLBRIDGE_WIRE_LAYOUT(RLCleanupReply)
RLBRIDGE_WIRE_LAYOUT(RLReturnReply, s.Double("total_reward", m.total_reward);)
RLBRIDGE_WIRE_LAYOUT(RLNumStepsReply, s.Int32("num_steps", m.num_steps);)
RLBRIDGE_WIRE_LAYOUT(RLNumEpisodesReply, s.Int32("num_episodes", m.num_episodes);)
RLBRIDGE_WIRE_LAYOUT(RLEpisodeReply, s.Int32("terminal", m.terminal);)
RLBRIDGE_WIRE_LAYOUT(RLAgentMessageReply, s.String("text", m.text);)
RLBRIDGE_WIRE_LAYOUT(RLEnvMessageReply, s.String("text", m.text);)
RLBRIDGE_WIRE_LAYOUT(RLTermReply)
RLBRIDGE_WIRE_LAYOUT(RLEnvStartReply, s.Abstract("observation", m.observation);)
RLBRIDGE_WIRE_LAYOUT(RLEnvStepReply, s.Int32("terminal", m.terminal); s.Double("reward", m.reward);
                     s.Abstract("observation", m.observation);)
RLBRIDGE_WIRE_LAYOUT(RLAgentStartReply, s.Abstract("action", m.action);)
RLBRIDGE_WIRE_LAYOUT(RLAgentStepReply, s.Abstract("action", m.action);)
RLBRIDGE_WIRE_LAYOUT(RLAgentEndReply)

#undef RLBRIDGE_WIRE_LAYOUT

// The handshake's code is its connection type, so only the payload is laid out.
template <class S, Is<Connect> M>
void Layout(S& s, M& m) {
  s.Raw("payload", m.payload);
}
template <>
inline constexpr std::string_view kMessageName<Connect> = "Connect";

}  // namespace rlbridge::wire::detail
