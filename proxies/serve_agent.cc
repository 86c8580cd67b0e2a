#include "proxies/serve_agent.h"

#include <algorithm>
#include <stdexcept>
#include <type_traits>
#include <variant>

#include "codec/taskspec/taskspec.h"
#include "core/registry.h"
#include "core/rng.h"
#include "proxies/control_messages.h"
#include "proxies/description_taskspec.h"
#include "proxies/served_component.h"
#include "proxies/wire_values.h"

namespace rlbridge::proxies {

// ---- ServedAgent<S, A>

template <class S, class A>
ServedAgent<S, A>::ServedAgent(std::unique_ptr<Agent<S, A>> agent, std::string name, std::uint64_t seed)
    : agent_(std::move(agent)), name_(std::move(name)) {
  Reseed(seed);
}

template <class S, class A>
ServedAgent<S, A>::~ServedAgent() = default;

template <class S, class A>
void ServedAgent<S, A>::Reseed(std::uint64_t seed) {
  learning_rng_ = std::make_unique<SeededRng>(seed, "agent");
  presentation_rng_ = std::make_unique<SeededRng>(seed, "presentation.agent");
  agent_->BindRng(frozen_ ? *presentation_rng_ : *learning_rng_);
}

template <class S, class A>
void ServedAgent<S, A>::SetLearningFrozen(bool frozen) {
  frozen_ = frozen;
  agent_->BindRng(frozen_ ? *presentation_rng_ : *learning_rng_);
}

template <class S, class A>
void ServedAgent<S, A>::AgentInit(std::string_view task_spec) {
  AgentTaskDescription<S, A> task = DescribeTaskForAgent<S, A>(task_spec, name_);
  try {
    agent_->ExperimentStarted(task.description);
  } catch (const std::runtime_error& error) {
    if (task.from_task_spec) throw;
    // An agent that needs bounds says so through SpaceDescription::Min/Max; tell why it has none.
    throw TaskSpecMismatch(name_ + " cannot start: " + task.note + "; " + error.what());
  }
  state_dimensions_ = task.from_task_spec ? std::optional(task.description.state.Dimensionality()) : std::nullopt;
  if (state_dimensions_) {
    // Sized once, so the per-step copies reuse this storage.
    sample_.previous_state.Resize(*state_dimensions_);
    sample_.current_state.Resize(*state_dimensions_);
    presentation_state_.Resize(*state_dimensions_);
    sample_.action.Resize(task.description.action.Dimensionality());
  }
  episode_open_ = false;
}

template <class S, class A>
void ServedAgent<S, A>::ReadObservation(const wire::AbstractType& observation, State<S>& into,
                                        const char* request) const {
  // Without a task spec the size is whatever arrives, as long as it is of S's type.
  const std::size_t own = std::is_same_v<S, int> ? observation.ints.size()
                                                 : observation.ints.size() + observation.doubles.size();
  const std::size_t expected = state_dimensions_.value_or(own);
  if (!CopyObservation<S>(observation, expected, into))
    throw std::runtime_error(name_ + ": " + request + " observation has " + DescribeContents(observation) +
                             "; it needs " + DescribeNeed<S>(expected) + " (the task spec's observations)");
  into.SetTerminal(false);
}

template <class S, class A>
wire::AbstractTypeView ServedAgent<S, A>::View(const Action<A>& action) const {
  return ViewOfValues<A>(action.Values());
}

template <class S, class A>
const Action<A>& ServedAgent<S, A>::ChooseLearning(const State<S>& state) {
  const Action<A>& action = agent_->GetActionWhenLearning(state);
  sample_.action.CopyFrom(action);
  return action;
}

template <class S, class A>
wire::AbstractTypeView ServedAgent<S, A>::AgentStart(const wire::AbstractType& observation) {
  if (frozen_) {
    ReadObservation(observation, presentation_state_, "kAgentStart");
    return View(agent_->GetActionWhenNotLearning(presentation_state_));
  }
  if (episode_open_) agent_->EpisodeEnded();  // RL_episode cut the last one at its step limit
  ReadObservation(observation, sample_.previous_state, "kAgentStart");
  agent_->EpisodeStarted(sample_.previous_state);
  episode_open_ = true;
  return View(ChooseLearning(sample_.previous_state));
}

template <class S, class A>
wire::AbstractTypeView ServedAgent<S, A>::AgentStep(double reward, const wire::AbstractType& observation) {
  if (frozen_) {
    ReadObservation(observation, presentation_state_, "kAgentStep");
    return View(agent_->GetActionWhenNotLearning(presentation_state_));
  }
  if (!episode_open_)
    throw std::runtime_error(name_ + ": kAgentStep outside an episode (no kAgentStart since the last end)");
  ReadObservation(observation, sample_.current_state, "kAgentStep");
  sample_.reward = reward;
  agent_->Learn(sample_);
  sample_.previous_state.CopyFrom(sample_.current_state);
  return View(ChooseLearning(sample_.previous_state));
}

template <class S, class A>
void ServedAgent<S, A>::AgentEnd(double reward) {
  if (frozen_ || !episode_open_) return;  // a presentation episode, or an end already delivered
  // agent_end carries no observation; the terminal flag is what Learn needs (no bootstrap).
  sample_.current_state.CopyFrom(sample_.previous_state);
  sample_.current_state.SetTerminal(true);
  sample_.reward = reward;
  agent_->Learn(sample_);
  episode_open_ = false;
  agent_->EpisodeEnded();
}

template <class S, class A>
void ServedAgent<S, A>::AgentCleanup() {
  if (episode_open_) agent_->EpisodeEnded();
  episode_open_ = false;
  agent_->ExperimentEnded();
}

template <class S, class A>
std::string ServedAgent<S, A>::AgentMessage(std::string_view text) {
  return AnswerAgentControl(text, *this);
}

template class ServedAgent<int, int>;
template class ServedAgent<double, int>;
template class ServedAgent<double, double>;

// ---- Control messages

std::string AnswerAgentControl(std::string_view text, ControllableAgentHandler& handler) {
  const ParsedControlMessage parsed = ParseControlMessage(text);
  switch (parsed.kind) {
    case ParsedControlMessage::Kind::kNotControl: return {};
    case ParsedControlMessage::Kind::kMalformed: return FormatErrorReply(parsed.problem);
    case ParsedControlMessage::Kind::kCommand: break;
  }
  switch (parsed.command.verb) {
    case ControlVerb::kHello:
      return FormatHelloReply({ControlVerb::kFreezeLearning, ControlVerb::kUnfreezeLearning, ControlVerb::kSeed});
    case ControlVerb::kFreezeLearning: handler.SetLearningFrozen(true); break;
    case ControlVerb::kUnfreezeLearning: handler.SetLearningFrozen(false); break;
    case ControlVerb::kSeed: handler.Reseed(parsed.command.seed); break;
  }
  return std::string(kControlOkReply);
}

// ---- AgentServer

namespace {

std::unique_ptr<ControllableAgentHandler> MakeSession(const ServeAgentOptions& options, ProblemType type) {
  std::unique_ptr<Component> component =
      MakeConfiguredComponent(ComponentKind::kAgent, options.name, type, options.parameters);
  auto typed = [&]<class S, class A>() -> std::unique_ptr<ControllableAgentHandler> {
    return std::make_unique<ServedAgent<S, A>>(
        std::unique_ptr<Agent<S, A>>(static_cast<Agent<S, A>*>(component.release())), options.name, options.seed);
  };
  if (type == ProblemTypeOf<int, int>()) return typed.operator()<int, int>();
  if (type == ProblemTypeOf<double, int>()) return typed.operator()<double, int>();
  return typed.operator()<double, double>();
}

}  // namespace

AgentServer::AgentServer(ServeAgentOptions options) : options_(std::move(options)) {
  const std::vector<ProblemType> types = RegisteredProblemTypes(ComponentKind::kAgent, options_.name);
  if (options_.problem_type) {
    bool found = false;
    for (const ProblemType& type : types) found = found || type == *options_.problem_type;
    if (!found)
      throw std::invalid_argument("agent '" + options_.name + "' does not exist for " + options_.problem_type->Name() +
                                  " (it exists for " + ProblemTypeList(types) + ")");
  }
  // Fail before connecting on a misspelt parameter or a bad value.
  for (const ProblemType& type : types)
    if (!options_.problem_type || type == *options_.problem_type)
      MakeConfiguredComponent(ComponentKind::kAgent, options_.name, type, options_.parameters);
}

AgentServer::~AgentServer() = default;

ProblemType AgentServer::ChooseProblemType(std::string_view task_spec) const {
  if (options_.problem_type) return *options_.problem_type;  // its fit is checked when describing
  const std::vector<ProblemType> registered = RegisteredProblemTypes(ComponentKind::kAgent, options_.name);
  const taskspec::ParseResult parsed = taskspec::Parse(task_spec);
  const auto* spec = std::get_if<taskspec::TaskSpec>(&parsed);
  if (!spec && registered.size() == 1) return registered.front();
  if (!spec)
    throw TaskSpecMismatch(options_.name + " exists for " + ProblemTypeList(registered) + " and the task spec " +
                           QuoteTaskSpec(task_spec) + " is not a Task Spec 3.0 that says which; give --problem-type");

  std::vector<ProblemType> fitting;
  for (const ProblemType& type : registered)
    if (FitsProblemType(*spec, type)) fitting.push_back(type);
  if (fitting.size() == 1) return fitting.front();
  // A later agent_init whose spec fits several types (e.g. no observations at all) keeps the type
  // of the session's earlier agent_init, rather than stopping a session that was going well.
  for (const ProblemType& type : fitting)
    if (chosen_ && type == *chosen_) return type;
  if (fitting.empty())
    throw TaskSpecMismatch(options_.name + " needs " + ProblemTypeList(registered) + " but the task spec has " +
                           DescribeShape(*spec) + ": " + QuoteTaskSpec(task_spec));
  throw TaskSpecMismatch("the task spec (" + DescribeShape(*spec) + ") fits " + options_.name + " for " +
                         ProblemTypeList(fitting) + "; give --problem-type");
}

void AgentServer::AgentInit(std::string_view task_spec) {
  const ProblemType type = ChooseProblemType(task_spec);
  // A repeated agent_init without cleanup starts over with a fresh agent, as a new experiment.
  session_ = MakeSession(options_, type);
  chosen_ = type;
  session_->SetLearningFrozen(frozen_);
  session_->AgentInit(task_spec);
}

ControllableAgentHandler& AgentServer::Session(const char* request) {
  if (!session_)
    throw std::runtime_error(options_.name + ": " + request + " before kAgentInit; the agent is built from the task spec");
  return *session_;
}

wire::AbstractTypeView AgentServer::AgentStart(const wire::AbstractType& observation) {
  return Session("kAgentStart").AgentStart(observation);
}

wire::AbstractTypeView AgentServer::AgentStep(double reward, const wire::AbstractType& observation) {
  return Session("kAgentStep").AgentStep(reward, observation);
}

void AgentServer::AgentEnd(double reward) { Session("kAgentEnd").AgentEnd(reward); }

void AgentServer::AgentCleanup() {
  if (session_) session_->AgentCleanup();
}

std::string AgentServer::AgentMessage(std::string_view text) { return AnswerAgentControl(text, *this); }

void AgentServer::SetLearningFrozen(bool frozen) {
  frozen_ = frozen;
  if (session_) session_->SetLearningFrozen(frozen);
}

void AgentServer::Reseed(std::uint64_t seed) {
  options_.seed = seed;  // also for an agent built later in this session
  if (session_) session_->Reseed(seed);
}

}  // namespace rlbridge::proxies
