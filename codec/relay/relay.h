// The RL-Glue core's glue logic as a sans-I/O state machine (no sockets, no clock).
//
// Feed it the experiment's requests and the agent's / environment's replies; each call returns
// the one thing to do next: send a request to the environment or the agent, answer the
// experiment, or give up on a peer that broke the protocol. It reproduces the reference core
// (rl_glue 3.04, src/RL_glue.c; PROTOCOL.md §5-§6) including the quirks visible on the wire:
//   * num_steps is 1 after RL_start / RL_env_start, +1 per non-terminal env step, reset by RL_init;
//   * RL_episode(n) runs at most n-1 env steps (n = 0: no limit) and does not call agent_end when
//     it cuts an episode off;
//   * the env step before any RL_start carries an empty action; after that it carries the most
//     recent action the agent returned (on any path, also kRLAgentStart / kRLAgentStep, because
//     the reference keeps a pointer to the agent-side action buffer, not a copy);
//   * a terminal RL_step reply carries that same most recent agent action, or an empty action if
//     no non-terminal RL_step has happened in the session yet;
//   * RL_init keeps the previous task spec when the environment answers with an empty one,
//     until RL_cleanup drops it;
//   * strings are forwarded up to their first NUL (the reference re-measures them with strlen);
//   * only terminal == 1 ends an episode, any other value is forwarded as sent.
// Every reply is checked against the request outstanding on that peer; a mismatch, or a reply
// nobody asked for, is a Fault naming the peer.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <variant>

#include "codec/wire/codes.h"
#include "codec/wire/messages.h"

namespace rlbridge::relay {

// The message pointers in these actions point into the Relay and stay valid until its next
// On... call: encode them right away. Reusing the Relay's buffers keeps a warm session from
// allocating per step.
struct SendToEnv {
  const wire::EnvRequest* request;
};
struct SendToAgent {
  const wire::AgentRequest* request;
};
struct ReplyToExperiment {
  const wire::ExperimentReply* reply;
  // True after kRLTerm: the reference answers `35, 0`, then ends the session as if the
  // experiment had closed.
  bool end_session = false;
};
// A peer broke the protocol; the session cannot go on. `reason` completes the sentence
// "<role> <address> ...", e.g. "answered kAgentStep (6) with kAgentEnd (7)".
struct Fault {
  wire::Role peer;
  std::string reason;
};
using Action = std::variant<SendToEnv, SendToAgent, ReplyToExperiment, Fault>;

// What RL_return / RL_num_steps / RL_num_episodes report (PROTOCOL.md §6).
struct Counters {
  double total_reward = 0;
  std::int32_t num_steps = 0;
  std::int32_t num_episodes = 0;
};

// Whole-session totals for the end-of-session summary; RL_init does not reset these.
struct Totals {
  std::uint64_t env_steps = 0;  // completed env steps (RL_step, RL_episode steps, RL_env_step)
  std::uint64_t episodes = 0;   // terminal env steps
  std::uint64_t experiment_requests = 0;
};

class Relay {
 public:
  Action OnExperimentRequest(const wire::ExperimentRequest& request);
  Action OnAgentReply(const wire::AgentReply& reply);
  Action OnEnvReply(const wire::EnvReply& reply);

  // No experiment request in progress: the next one may be fed.
  bool idle() const { return stage_ == Stage::kIdle; }
  // The code the agent / environment owes us a reply for, if any.
  std::optional<wire::Code> awaited_from_agent() const { return awaited_from_agent_; }
  std::optional<wire::Code> awaited_from_env() const { return awaited_from_env_; }
  // The experiment request being served (meaningful when !idle()).
  wire::Code current_request() const { return current_request_; }

  const Counters& counters() const { return counters_; }
  const Totals& totals() const { return totals_; }

 private:
  enum class Stage : std::uint8_t {
    kIdle,
    kInitEnv, kInitAgent,            // RL_init: env_init, then agent_init
    kStartEnv, kStartAgent,          // RL_start (also the start of RL_episode)
    kStepEnv, kStepAgent,            // RL_step (also each step of RL_episode)
    kCleanupEnv, kCleanupAgent,      // RL_cleanup: env_cleanup, then agent_cleanup
    kAgentMessage, kEnvMessage,      // RL_agent_message / RL_env_message
    kEnvStartOnly, kEnvStepOnly,     // kRLEnvStart / kRLEnvStep
    kAgentStartOnly, kAgentStepOnly, kAgentEndOnly,  // kRLAgentStart / Step / End
  };

  Action SendEnv();
  Action SendAgent();
  Action Reply(bool end_session = false);
  Action UnexpectedReply(wire::Role peer, std::int32_t received);

  Action BeginStart();
  Action BeginStep();
  Action ContinueEpisode(std::int32_t terminal);

  Action OnEnvStepResult(const wire::EnvStepResult& result);
  Action OnAgentAction(const wire::AbstractType& action, Stage stage);

  Stage stage_ = Stage::kIdle;
  wire::Code current_request_ = wire::Code::kRLInit;
  std::optional<wire::Code> awaited_from_agent_;
  std::optional<wire::Code> awaited_from_env_;

  Counters counters_;
  Totals totals_;

  // RL_episode in progress: its step limit (0 = none).
  bool in_episode_ = false;
  std::uint32_t episode_max_steps_ = 0;

  // The latest action the agent returned, and the two reference pointers that alias it:
  // last_action (what RL_step sends to env_step; set by RL_start and non-terminal RL_step) and
  // the action of the RL_step reply (set by non-terminal RL_step only).
  wire::AbstractType agent_action_;
  bool last_action_set_ = false;
  bool step_reply_action_set_ = false;
  wire::AbstractType empty_action_;

  // env_init's stored task spec: replaced only by a non-empty reply, dropped by RL_cleanup.
  std::string task_spec_;
  // The env step result of the step in progress (the RL_step reply is built from it).
  std::int32_t step_terminal_ = 0;
  double step_reward_ = 0;

  wire::EnvRequest env_request_;
  wire::AgentRequest agent_request_;
  wire::ExperimentReply experiment_reply_;
};

}  // namespace rlbridge::relay
