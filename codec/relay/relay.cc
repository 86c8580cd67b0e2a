#include "codec/relay/relay.h"

#include <string_view>
#include <type_traits>

namespace rlbridge::relay {
namespace {

using wire::Code;
using wire::Role;

// The message of type T held by `v`, reusing its storage when it already holds a T (so its
// vectors keep their capacity from step to step).
template <class T, class Variant>
T& Reuse(Variant& v) {
  if (auto* held = std::get_if<T>(&v)) return *held;
  return v.template emplace<T>();
}

template <class Variant>
Code CodeOf(const Variant& v) {
  return std::visit([](const auto& m) { return std::remove_cvref_t<decltype(m)>::kCode; }, v);
}

// The reference measures every string it forwards with strlen (PROTOCOL.md §3, "String").
std::string_view UpToFirstNul(const std::string& text) {
  return std::string_view(text).substr(0, text.find('\0'));
}

// The reference's counters are C ints; wrap like two's complement instead of overflowing.
std::int32_t Increment(std::int32_t value) {
  return static_cast<std::int32_t>(static_cast<std::uint32_t>(value) + 1u);
}

}  // namespace

Action Relay::SendEnv() {
  awaited_from_env_ = CodeOf(env_request_);
  return SendToEnv{&env_request_};
}

Action Relay::SendAgent() {
  awaited_from_agent_ = CodeOf(agent_request_);
  return SendToAgent{&agent_request_};
}

Action Relay::Reply(bool end_session) {
  stage_ = Stage::kIdle;
  in_episode_ = false;
  return ReplyToExperiment{&experiment_reply_, end_session};
}

Action Relay::UnexpectedReply(Role peer, std::int32_t received) {
  const auto& awaited = peer == Role::kAgent ? awaited_from_agent_ : awaited_from_env_;
  if (!awaited) {
    return Fault{peer, "sent " + wire::DescribeCode(received) + " while no request was outstanding"};
  }
  return Fault{peer, "answered " + wire::DescribeCode(wire::ToInt(*awaited)) + " with " +
                         wire::DescribeCode(received)};
}

// ---- experiment requests (PROTOCOL.md §5 table, in the order of the reference handlers)

Action Relay::OnExperimentRequest(const wire::ExperimentRequest& request) {
  if (!idle()) {
    return Fault{Role::kExperiment, "sent " + wire::DescribeCode(wire::ToInt(CodeOf(request))) + " before " +
                                        wire::DescribeCode(wire::ToInt(current_request_)) + " was answered"};
  }
  current_request_ = CodeOf(request);
  ++totals_.experiment_requests;
  return std::visit(
      [this](const auto& m) -> Action {
        using M = std::remove_cvref_t<decltype(m)>;
        if constexpr (std::is_same_v<M, wire::RLInit>) {
          stage_ = Stage::kInitEnv;
          env_request_.emplace<wire::EnvInit>();
          return SendEnv();
        } else if constexpr (std::is_same_v<M, wire::RLStart>) {
          return BeginStart();
        } else if constexpr (std::is_same_v<M, wire::RLStep>) {
          return BeginStep();
        } else if constexpr (std::is_same_v<M, wire::RLCleanup>) {
          stage_ = Stage::kCleanupEnv;
          env_request_.emplace<wire::EnvCleanup>();
          return SendEnv();
        } else if constexpr (std::is_same_v<M, wire::RLReturn>) {
          experiment_reply_.emplace<wire::RLReturnReply>(wire::RLReturnReply{.total_reward = counters_.total_reward});
          return Reply();
        } else if constexpr (std::is_same_v<M, wire::RLNumSteps>) {
          experiment_reply_.emplace<wire::RLNumStepsReply>(wire::RLNumStepsReply{.num_steps = counters_.num_steps});
          return Reply();
        } else if constexpr (std::is_same_v<M, wire::RLNumEpisodes>) {
          experiment_reply_.emplace<wire::RLNumEpisodesReply>(
              wire::RLNumEpisodesReply{.num_episodes = counters_.num_episodes});
          return Reply();
        } else if constexpr (std::is_same_v<M, wire::RLEpisode>) {
          in_episode_ = true;
          episode_max_steps_ = m.max_steps;
          return BeginStart();
        } else if constexpr (std::is_same_v<M, wire::RLAgentMessage>) {
          stage_ = Stage::kAgentMessage;
          Reuse<wire::AgentMessage>(agent_request_).text = UpToFirstNul(m.text);
          return SendAgent();
        } else if constexpr (std::is_same_v<M, wire::RLEnvMessage>) {
          stage_ = Stage::kEnvMessage;
          Reuse<wire::EnvMessage>(env_request_).text = UpToFirstNul(m.text);
          return SendEnv();
        } else if constexpr (std::is_same_v<M, wire::RLTerm>) {
          experiment_reply_.emplace<wire::RLTermReply>();
          return Reply(/*end_session=*/true);
        } else if constexpr (std::is_same_v<M, wire::RLEnvStart>) {
          counters_.total_reward = 0;
          counters_.num_steps = 1;
          stage_ = Stage::kEnvStartOnly;
          env_request_.emplace<wire::EnvStart>();
          return SendEnv();
        } else if constexpr (std::is_same_v<M, wire::RLEnvStep>) {
          stage_ = Stage::kEnvStepOnly;
          Reuse<wire::EnvStep>(env_request_).action = m.action;
          return SendEnv();
        } else if constexpr (std::is_same_v<M, wire::RLAgentStart>) {
          stage_ = Stage::kAgentStartOnly;
          Reuse<wire::AgentStart>(agent_request_).observation = m.observation;
          return SendAgent();
        } else if constexpr (std::is_same_v<M, wire::RLAgentStep>) {
          stage_ = Stage::kAgentStepOnly;
          auto& step = Reuse<wire::AgentStep>(agent_request_);
          step.reward = m.reward;
          step.observation = m.observation;
          return SendAgent();
        } else {
          static_assert(std::is_same_v<M, wire::RLAgentEnd>, "every ExperimentRequest is handled");
          stage_ = Stage::kAgentEndOnly;
          Reuse<wire::AgentEnd>(agent_request_).reward = m.reward;
          return SendAgent();
        }
      },
      request);
}

Action Relay::BeginStart() {
  // RL_start sets the counters before it calls env_start.
  counters_.total_reward = 0;
  counters_.num_steps = 1;
  stage_ = Stage::kStartEnv;
  env_request_.emplace<wire::EnvStart>();
  return SendEnv();
}

Action Relay::BeginStep() {
  stage_ = Stage::kStepEnv;
  Reuse<wire::EnvStep>(env_request_).action = last_action_set_ ? agent_action_ : empty_action_;
  return SendEnv();
}

// RL_episode's loop: `while (!terminal && (n == 0 || num_steps < n)) RL_step();`
Action Relay::ContinueEpisode(std::int32_t terminal) {
  const bool under_limit =
      episode_max_steps_ == 0 || static_cast<std::uint32_t>(counters_.num_steps) < episode_max_steps_;
  if (terminal == 0 && under_limit) return BeginStep();
  experiment_reply_.emplace<wire::RLEpisodeReply>(wire::RLEpisodeReply{.terminal = terminal});
  return Reply();
}

// ---- environment replies

Action Relay::OnEnvReply(const wire::EnvReply& reply) {
  const Code code = CodeOf(reply);
  if (!awaited_from_env_ || code != *awaited_from_env_) return UnexpectedReply(Role::kEnvironment, wire::ToInt(code));
  awaited_from_env_.reset();
  return std::visit(
      [this](const auto& m) -> Action {
        using M = std::remove_cvref_t<decltype(m)>;
        if constexpr (std::is_same_v<M, wire::EnvInitTaskSpec>) {
          if (!m.task_spec.empty()) task_spec_ = m.task_spec;
          stage_ = Stage::kInitAgent;
          Reuse<wire::AgentInit>(agent_request_).task_spec = UpToFirstNul(task_spec_);
          return SendAgent();
        } else if constexpr (std::is_same_v<M, wire::EnvStartObservation>) {
          if (stage_ == Stage::kEnvStartOnly) {
            Reuse<wire::RLEnvStartReply>(experiment_reply_).observation = m.observation;
            return Reply();
          }
          stage_ = Stage::kStartAgent;
          Reuse<wire::AgentStart>(agent_request_).observation = m.observation;
          Reuse<wire::RLStartReply>(experiment_reply_).observation = m.observation;
          return SendAgent();
        } else if constexpr (std::is_same_v<M, wire::EnvStepResult>) {
          return OnEnvStepResult(m);
        } else if constexpr (std::is_same_v<M, wire::EnvCleanupDone>) {
          task_spec_.clear();  // env_cleanup frees the stored copy
          stage_ = Stage::kCleanupAgent;
          agent_request_.emplace<wire::AgentCleanup>();
          return SendAgent();
        } else if constexpr (std::is_same_v<M, wire::EnvMessageReply>) {
          Reuse<wire::RLEnvMessageReply>(experiment_reply_).text = UpToFirstNul(m.text);
          return Reply();
        } else {
          // TermDone: we never send kRLTerm while a request is outstanding, so the code check
          // above already rejected it; kept for the exhaustive visit.
          return UnexpectedReply(Role::kEnvironment, wire::ToInt(Code::kRLTerm));
        }
      },
      reply);
}

Action Relay::OnEnvStepResult(const wire::EnvStepResult& result) {
  counters_.total_reward += result.reward;
  const bool terminal = result.terminal == 1;  // the reference tests `terminal == 1` only
  if (terminal) {
    counters_.num_episodes = Increment(counters_.num_episodes);
    ++totals_.episodes;
  } else {
    counters_.num_steps = Increment(counters_.num_steps);
  }

  if (stage_ == Stage::kEnvStepOnly) {
    ++totals_.env_steps;
    auto& out = Reuse<wire::RLEnvStepReply>(experiment_reply_);
    out.terminal = result.terminal;
    out.reward = result.reward;
    out.observation = result.observation;
    return Reply();
  }

  step_terminal_ = result.terminal;
  step_reward_ = result.reward;
  if (!in_episode_) {
    // RL_episode never reads the per-step reply, so only RL_step builds it.
    auto& out = Reuse<wire::RLStepReply>(experiment_reply_);
    out.terminal = result.terminal;
    out.reward = result.reward;
    out.observation = result.observation;
  }
  stage_ = Stage::kStepAgent;
  if (terminal) {
    agent_request_.emplace<wire::AgentEnd>(wire::AgentEnd{.reward = result.reward});
  } else {
    auto& step = Reuse<wire::AgentStep>(agent_request_);
    step.reward = result.reward;
    step.observation = result.observation;
  }
  return SendAgent();
}

// ---- agent replies

Action Relay::OnAgentReply(const wire::AgentReply& reply) {
  const Code code = CodeOf(reply);
  if (!awaited_from_agent_ || code != *awaited_from_agent_) return UnexpectedReply(Role::kAgent, wire::ToInt(code));
  awaited_from_agent_.reset();
  return std::visit(
      [this](const auto& m) -> Action {
        using M = std::remove_cvref_t<decltype(m)>;
        if constexpr (std::is_same_v<M, wire::AgentInitDone>) {
          counters_ = Counters{};
          Reuse<wire::RLInitReply>(experiment_reply_).task_spec = UpToFirstNul(task_spec_);
          return Reply();
        } else if constexpr (std::is_same_v<M, wire::AgentStartAction>) {
          return OnAgentAction(m.action, stage_);
        } else if constexpr (std::is_same_v<M, wire::AgentStepAction>) {
          return OnAgentAction(m.action, stage_);
        } else if constexpr (std::is_same_v<M, wire::AgentEndDone>) {
          if (stage_ == Stage::kAgentEndOnly) {
            experiment_reply_.emplace<wire::RLAgentEndReply>();
            return Reply();
          }
          // The terminal step of RL_step / RL_episode: agent_end does not produce an action.
          ++totals_.env_steps;
          if (in_episode_) return ContinueEpisode(step_terminal_);
          Reuse<wire::RLStepReply>(experiment_reply_).action = step_reply_action_set_ ? agent_action_ : empty_action_;
          return Reply();
        } else if constexpr (std::is_same_v<M, wire::AgentCleanupDone>) {
          experiment_reply_.emplace<wire::RLCleanupReply>();
          return Reply();
        } else if constexpr (std::is_same_v<M, wire::AgentMessageReply>) {
          Reuse<wire::RLAgentMessageReply>(experiment_reply_).text = UpToFirstNul(m.text);
          return Reply();
        } else {
          return UnexpectedReply(Role::kAgent, wire::ToInt(Code::kRLTerm));
        }
      },
      reply);
}

Action Relay::OnAgentAction(const wire::AbstractType& action, Stage stage) {
  agent_action_ = action;  // the agent-side buffer every reference action pointer aliases
  switch (stage) {
    case Stage::kAgentStartOnly:
      Reuse<wire::RLAgentStartReply>(experiment_reply_).action = agent_action_;
      return Reply();
    case Stage::kAgentStepOnly:
      Reuse<wire::RLAgentStepReply>(experiment_reply_).action = agent_action_;
      return Reply();
    case Stage::kStartAgent:
      last_action_set_ = true;
      if (in_episode_) return ContinueEpisode(0);
      Reuse<wire::RLStartReply>(experiment_reply_).action = agent_action_;
      return Reply();
    default:  // Stage::kStepAgent, non-terminal
      last_action_set_ = true;
      step_reply_action_set_ = true;
      ++totals_.env_steps;
      if (in_episode_) return ContinueEpisode(step_terminal_);
      Reuse<wire::RLStepReply>(experiment_reply_).action = agent_action_;
      return Reply();
  }
}

}  // namespace rlbridge::relay
