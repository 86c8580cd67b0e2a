// A native Agent<S, A> served to an RL-Glue core: the agent side of a session, as a
// client::AgentHandler (codec/client/agent_client.h runs the socket loop).
//
//   agent_init(spec)    spec -> description (description_taskspec.h) -> ExperimentStarted
//   agent_start(obs)    EpisodeStarted(obs), then GetActionWhenLearning(obs)
//   agent_step(r, obs)  Learn(previous state, previous action, obs, r), then GetActionWhenLearning
//   agent_end(r)        Learn(previous state, previous action, terminal, r), then EpisodeEnded
//   agent_cleanup       ExperimentEnded
//   agent_message       rlbridge/1 control messages (control_messages.h); anything else gets ""
//
// RL-Glue never tells an agent that RL_episode cut an episode at its step limit (PROTOCOL.md §6:
// agent_end is not called), so an agent_start or agent_cleanup that finds an episode still open
// first calls EpisodeEnded for it, as the native loop does at a step limit.
//
// While learning is frozen (rlbridge/1 freeze-learning), agent_start and agent_step answer with
// GetActionWhenNotLearning and agent_end does nothing: no EpisodeStarted/Learn/EpisodeEnded, the
// open learning episode's previous state and action are kept, and the agent draws from its own
// "presentation.agent" stream, so after unfreeze the learning episode continues exactly as if the
// presentation had not happened (the native Experiment::PresentationStep's promise).
//
// Random streams: SeededRng(seed, "agent") and (seed, "presentation.agent"), the names the native
// experiment uses, so serving with --seed S draws what `rlbridge run --seed S` draws.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "codec/client/agent_client.h"
#include "core/component.h"
#include "core/types.h"

namespace rlbridge::proxies {

// What both the typed session and the lazy server below answer to control messages.
class ControllableAgentHandler : public client::AgentHandler {
 public:
  virtual void SetLearningFrozen(bool frozen) = 0;
  virtual void Reseed(std::uint64_t seed) = 0;
};

template <class S, class A>
class ServedAgent final : public ControllableAgentHandler {
 public:
  // `name` is how errors name the agent ("q-learning").
  ServedAgent(std::unique_ptr<Agent<S, A>> agent, std::string name, std::uint64_t seed);
  ~ServedAgent() override;

  void AgentInit(std::string_view task_spec) override;
  wire::AbstractTypeView AgentStart(const wire::AbstractType& observation) override;
  wire::AbstractTypeView AgentStep(double reward, const wire::AbstractType& observation) override;
  void AgentEnd(double reward) override;
  void AgentCleanup() override;
  std::string AgentMessage(std::string_view text) override;

  void SetLearningFrozen(bool frozen) override;
  void Reseed(std::uint64_t seed) override;
  bool learning_frozen() const { return frozen_; }
  Agent<S, A>& agent() { return *agent_; }

 private:
  // Copies the observation into `into` (no allocation once warm); throws if its element type or
  // size does not fit the described state space.
  void ReadObservation(const wire::AbstractType& observation, State<S>& into, const char* request) const;
  wire::AbstractTypeView View(const Action<A>& action) const;
  const Action<A>& ChooseLearning(const State<S>& state);

  std::unique_ptr<Agent<S, A>> agent_;
  std::string name_;
  std::unique_ptr<Rng> learning_rng_;
  std::unique_ptr<Rng> presentation_rng_;
  bool frozen_ = false;
  bool episode_open_ = false;
  std::optional<std::size_t> state_dimensions_;  // nullopt while no task spec described them
  Sample<S, A> sample_;                           // previous state/action of the learning episode
  State<S> presentation_state_;
};

// The agent by name, built at agent_init for the problem type the task spec describes (or the one
// given), with parameters and a seed; control messages that come before agent_init are kept and
// applied when it is built. One server per session.
struct ServeAgentOptions {
  // Default member initialisers let `{.name = "q-learning", .seed = 3}` leave the rest without warnings.
  std::string name = {};
  std::optional<ProblemType> problem_type = std::nullopt;
  // Paths relative to the agent: ("epsilon", "0.05"), ("policy.temperature", "2").
  std::vector<std::pair<std::string, std::string>> parameters = {};
  std::uint64_t seed = 0;
};

class AgentServer final : public ControllableAgentHandler {
 public:
  // Checks now that the name exists (for the problem type, if given) and that every parameter
  // applies to it; throws std::invalid_argument or ParameterError naming what is valid.
  explicit AgentServer(ServeAgentOptions options);
  ~AgentServer() override;

  // Throws TaskSpecMismatch when no registration of the name fits the task spec, saying what the
  // spec has and which problem types the agent exists for.
  void AgentInit(std::string_view task_spec) override;
  wire::AbstractTypeView AgentStart(const wire::AbstractType& observation) override;
  wire::AbstractTypeView AgentStep(double reward, const wire::AbstractType& observation) override;
  void AgentEnd(double reward) override;
  void AgentCleanup() override;
  std::string AgentMessage(std::string_view text) override;
  void SetLearningFrozen(bool frozen) override;
  void Reseed(std::uint64_t seed) override;

  // The problem type chosen at the last agent_init; nullopt before.
  std::optional<ProblemType> problem_type() const { return chosen_; }

 private:
  ControllableAgentHandler& Session(const char* request);
  ProblemType ChooseProblemType(std::string_view task_spec) const;

  ServeAgentOptions options_;
  bool frozen_ = false;
  std::optional<ProblemType> chosen_;
  std::unique_ptr<ControllableAgentHandler> session_;
};

// The answer to a control message for an agent (used by both classes above).
std::string AnswerAgentControl(std::string_view text, ControllableAgentHandler& handler);

extern template class ServedAgent<int, int>;
extern template class ServedAgent<double, int>;
extern template class ServedAgent<double, double>;

}  // namespace rlbridge::proxies
