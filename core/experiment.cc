#include "core/experiment.h"

#include <algorithm>
#include <exception>
#include <stdexcept>

#include "core/registry.h"

namespace rlbridge {

namespace {

std::string NameOf(const Component& component, const char* fallback) {
  const ComponentInfo* info = Registry::Instance().FindByClass(component);
  return info ? info->name : fallback;
}

}  // namespace

template <class S, class A>
Experiment<S, A>::Experiment(std::unique_ptr<Agent<S, A>> agent, std::unique_ptr<Environment<S, A>> environment,
                             ExperimentConfig config)
    : agent_(std::move(agent)),
      environment_(std::move(environment)),
      agent_name_(NameOf(*agent_, "agent")),
      environment_name_(NameOf(*environment_, "environment")),
      rng_factory_(config.rng_factory ? std::move(config.rng_factory) : SeededRngFactory(config.seed)),
      agent_rng_(rng_factory_("agent")),
      environment_rng_(rng_factory_("environment")) {
  agent_->BindRng(*agent_rng_);
  environment_->BindRng(*environment_rng_);
  reported_.Publish("step", "steps taken so far in the current episode",
                    [this]() -> std::optional<double> { return static_cast<double>(episode_step_); });
  reported_.Publish(
      "episode", "number of the current episode, from 1",
      [this]() -> std::optional<double> { return static_cast<double>(episode_number_); }, ValueCadence::kEpisode);
  reported_.Publish("total_steps", "steps taken in the whole run",
                    [this]() -> std::optional<double> { return static_cast<double>(total_steps_); });
  reported_.Publish("reward", "reward of the last step", [this] { return last_reward_; });
  reported_.Publish("episode_return", "sum of rewards of the last finished episode",
                    [this] { return last_episode_return_; }, ValueCadence::kEpisode);
  reported_.Publish("episode_length", "steps of the last finished episode", [this] { return last_episode_length_; },
                    ValueCadence::kEpisode);
  for (const auto& [path, value] : config.parameters) SetParameter(path, value);
}

template <class S, class A>
Experiment<S, A>::~Experiment() = default;

template <class S, class A>
typename Experiment<S, A>::Target Experiment<S, A>::Resolve(std::string_view path) const {
  const auto dot = path.find('.');
  const std::string_view root = path.substr(0, dot);
  const std::string_view rest = dot == std::string_view::npos ? std::string_view() : path.substr(dot + 1);
  auto resolve_in = [&](Component* component, const std::string& label) -> Target {
    return {&component->Parameters().Resolve(rest, label), component};
  };
  if (root == "agent") return resolve_in(agent_.get(), agent_name_);
  if (root == "environment" || root == "env") return resolve_in(environment_.get(), environment_name_);
  if (root == "experiment") return {&Parametrized::Parameters().Resolve(rest, "the experiment"), nullptr};
  std::string message = "parameter path '" + std::string(path) + "' must start with agent., environment. or experiment.";
  if (auto closest = ClosestName(root, {"agent", "environment", "experiment"}))
    message += "; did you mean '" + *closest + "." + std::string(rest) + "'?";
  throw ParameterError(message);
}

template <class S, class A>
void Experiment<S, A>::Apply(const Target& target, std::string_view value) {
  target.parameter->SetText(value);
  if (!target.component) return;
  current_call_ = "ParametersChanged";
  target.component->ParametersChanged();
  // The presentation copy mirrors the environment's parameters, so it shows the same task.
  if (target.component == environment_.get() && presentation_environment_) {
    presentation_environment_->Parameters().CopyValuesFrom(environment_->Parameters());
    presentation_environment_->ParametersChanged();
  }
}

template <class S, class A>
void Experiment<S, A>::SetParameter(std::string_view path, std::string_view value) {
  if (running_) throw std::logic_error("SetParameter during a run; use RequestParameterChange");
  Target target = Resolve(path);
  try {
    Apply(target, value);
  } catch (const ParameterError& error) {
    throw ParameterError(std::string(path) + ": " + error.what());
  }
}

template <class S, class A>
void Experiment<S, A>::RequestParameterChange(std::string_view path, std::string_view value) {
  Target target = Resolve(path);
  try {
    target.parameter->Check(value);
  } catch (const ParameterError& error) {
    throw ParameterError(std::string(path) + ": " + error.what());
  }
  if (running_ && target.parameter->WhenChangeable() == Changeable::kBeforeStart)
    throw ParameterError(std::string(path) + " can only be set before the experiment starts (" +
                         target.parameter->Description() + ")");
  std::lock_guard lock(changes_mutex_);
  queued_changes_.push_back({std::string(path), std::string(value)});
  changes_pending_ = true;
}

template <class S, class A>
void Experiment<S, A>::ApplyQueuedChanges() {
  {
    std::lock_guard lock(changes_mutex_);
    changes_to_apply_.swap(queued_changes_);
    changes_pending_ = false;
  }
  for (const Change& change : changes_to_apply_) Apply(Resolve(change.path), change.value);
  changes_to_apply_.clear();
}

template <class S, class A>
std::vector<ParameterInfo> Experiment<S, A>::Parameters() const {
  std::vector<ParameterInfo> all = Parametrized::Parameters().Describe("experiment.");
  for (auto& info : agent_->Parameters().Describe("agent.")) all.push_back(std::move(info));
  for (auto& info : environment_->Parameters().Describe("environment.")) all.push_back(std::move(info));
  return all;
}

template <class S, class A>
const ReportedValues* Experiment<S, A>::Source(std::string_view name) const {
  if (name == "experiment") return &reported_;
  if (name == "agent") return &agent_->Reported();
  if (name == "environment" || name == "env") return &environment_->Reported();
  return nullptr;
}

template <class S, class A>
void Experiment<S, A>::Notify(void (ExperimentObserver::*event)()) {
  // Left set if an observer throws, so Run lets that exception propagate instead of reporting it as
  // a component failure.
  in_observer_ = true;
  for (ExperimentObserver* observer : observers_) (observer->*event)();
  in_observer_ = false;
}

template <class S, class A>
void Experiment<S, A>::StartEpisode() {
  episode_step_ = 0;
  episode_return_ = 0;
  ++episode_number_;
  current_call_ = "environment StartEpisode";
  environment_->StartEpisode();
  current_call_ = "agent EpisodeStarted";
  agent_->EpisodeStarted(environment_->CurrentState());
  Notify(&ExperimentObserver::EpisodeStarted);
}

template <class S, class A>
void Experiment<S, A>::EndEpisode() {
  ++episodes_completed_;
  last_episode_return_ = episode_return_;
  last_episode_length_ = static_cast<double>(episode_step_);
  current_call_ = "agent EpisodeEnded";
  agent_->EpisodeEnded();
  Notify(&ExperimentObserver::EpisodeEnded);
}

template <class S, class A>
void Experiment<S, A>::Step() {
  sample_.previous_state.CopyFrom(environment_->CurrentState());
  current_call_ = "agent GetActionWhenLearning";
  const Action<A>& action = agent_->GetActionWhenLearning(sample_.previous_state);
  if (action.Dimensionality() != action_dimensionality_)
    throw std::runtime_error(agent_name_ + " returned an action of " + std::to_string(action.Dimensionality()) +
                             " dimensions; " + environment_name_ + "'s action space has " +
                             std::to_string(action_dimensionality_));
  sample_.action.CopyFrom(action);
  current_call_ = "environment PerformAction";
  sample_.reward = environment_->PerformAction(sample_.action);
  sample_.current_state.CopyFrom(environment_->CurrentState());
  current_call_ = "agent Learn";
  agent_->Learn(sample_);
  ++episode_step_;
  ++total_steps_;
  episode_return_ += sample_.reward;
  last_reward_ = sample_.reward;
  Notify(&ExperimentObserver::StepDone);
}

template <class S, class A>
bool Experiment<S, A>::IsEndOfEpisode() const {
  return sample_.IsTerminal() || environment_->EpisodeTruncated() ||
         (episode_step_limit_ > 0 && episode_step_ >= episode_step_limit_) ||
         (total_step_limit_ > 0 && total_steps_ >= total_step_limit_);
}

template <class S, class A>
bool Experiment<S, A>::IsEndOfExperiment() const {
  return (episode_limit_ > 0 && episodes_completed_ >= episode_limit_) ||
         (total_step_limit_ > 0 && total_steps_ >= total_step_limit_);
}

template <class S, class A>
void Experiment<S, A>::StartPresentationEpisode() {
  if (!presentation_environment_) {
    presentation_agent_rng_ = rng_factory_("presentation.agent");
    presentation_environment_rng_ = rng_factory_("presentation.environment");
    presentation_environment_ = environment_->Clone();
    presentation_environment_->BindRng(*presentation_environment_rng_);
  }
  presentation_environment_->StartEpisode();
  presentation_episode_step_ = 0;
  presentation_episode_ended_ = false;
}

template <class S, class A>
bool Experiment<S, A>::PresentationStep() {
  if (!presentation_environment_ || presentation_episode_ended_) StartPresentationEpisode();
  // The agent draws from the presentation stream meanwhile, so its learning stream is untouched.
  struct Rebind {
    Agent<S, A>& agent;
    Rng* learning_rng;
    ~Rebind() { agent.BindRng(*learning_rng); }
  } rebind{*agent_, agent_->BoundRng()};
  agent_->BindRng(*presentation_agent_rng_);
  const Action<A>& action = agent_->GetActionWhenNotLearning(presentation_environment_->CurrentState());
  presentation_environment_->PerformAction(action);
  ++presentation_episode_step_;
  presentation_episode_ended_ = presentation_environment_->CurrentState().IsTerminal() ||
                                (episode_step_limit_ > 0 && presentation_episode_step_ >= episode_step_limit_);
  return presentation_episode_ended_;
}

template <class S, class A>
std::string Experiment<S, A>::Where() const {
  return "episode " + std::to_string(episode_number_) + ", step " + std::to_string(episode_step_ + 1) + ": " +
         current_call_;
}

template <class S, class A>
void Experiment<S, A>::FinishComponents(RunResult& result) {
  // Both always hear the end, even after one of them failed; the first failure is the one reported.
  auto finish = [&](const char* who, auto&& call) {
    try {
      call();
    } catch (const std::exception& error) {
      if (result.outcome != RunResult::Outcome::kFailed) {
        result.outcome = RunResult::Outcome::kFailed;
        result.error = std::string(who) + " ExperimentEnded failed: " + error.what();
      }
    }
  };
  finish("agent", [&] { agent_->ExperimentEnded(); });
  finish("environment", [&] { environment_->ExperimentEnded(); });
}

template <class S, class A>
RunResult Experiment<S, A>::Run(std::span<ExperimentObserver* const> observers, std::stop_token stop) {
  if (running_.exchange(true)) throw std::logic_error("Experiment::Run called while already running");
  struct NotRunning {
    std::atomic<bool>& running;
    ~NotRunning() { running = false; }
  } not_running{running_};
  observers_ = observers;

  RunResult result;
  episode_step_ = episode_number_ = episodes_completed_ = total_steps_ = 0;
  episode_return_ = 0;
  last_reward_ = last_episode_return_ = last_episode_length_ = std::nullopt;
  sample_.reward = 0;
  sample_.current_state.SetTerminal(false);
  std::exception_ptr observer_error;
  bool started_notified = false;

  try {
    if (changes_pending_) ApplyQueuedChanges();
    current_call_ = "environment Description";
    const EnvironmentDescription<S, A> description = environment_->Description();
    action_dimensionality_ = description.action.Dimensionality();
    // Size the sample once so the step copies reuse its storage.
    sample_.previous_state.Resize(description.state.Dimensionality());
    sample_.current_state.Resize(description.state.Dimensionality());
    sample_.action.Resize(action_dimensionality_);
    current_call_ = "agent ExperimentStarted";
    agent_->ExperimentStarted(description);
    started_notified = true;
    Notify(&ExperimentObserver::ExperimentStarted);

    const bool lazy = lazy_episode_end_;
    StartEpisode();
    while (!(lazy && IsEndOfExperiment())) {
      if (stop.stop_requested()) {
        result.outcome = RunResult::Outcome::kStopped;
        break;
      }
      if (changes_pending_.load(std::memory_order_relaxed)) ApplyQueuedChanges();
      if (lazy && IsEndOfEpisode()) {
        EndEpisode();
        StartEpisode();
      }
      Step();
      for (int i = 0; i < presentation_steps_; ++i) {
        current_call_ = "presentation step";
        PresentationStep();
      }
      if (!lazy && IsEndOfEpisode()) {
        EndEpisode();
        if (IsEndOfExperiment()) break;
        StartEpisode();
      }
    }
  } catch (...) {
    if (in_observer_) {
      observer_error = std::current_exception();
      in_observer_ = false;
    } else {
      result.outcome = RunResult::Outcome::kFailed;
      try {
        throw;
      } catch (const std::exception& error) {
        result.error = Where() + " failed: " + error.what();
      } catch (...) {
        result.error = Where() + " failed with an exception that is not a std::exception";
      }
      result.error += "; run ended, ExperimentEnded delivered";
    }
  }

  FinishComponents(result);
  result.episodes_completed = episodes_completed_;
  result.total_steps = total_steps_;
  if (!started_notified) Notify(&ExperimentObserver::ExperimentStarted);
  Notify(&ExperimentObserver::ExperimentEnded);
  observers_ = {};
  if (observer_error) std::rethrow_exception(observer_error);
  return result;
}

template class Experiment<int, int>;
template class Experiment<double, int>;
template class Experiment<double, double>;

namespace {

template <class S, class A>
std::unique_ptr<ExperimentRunner> MakeTyped(std::string_view agent_name, std::string_view environment_name,
                                            ExperimentConfig config) {
  const Registry& registry = Registry::Instance();
  return std::make_unique<Experiment<S, A>>(registry.MakeAgent<S, A>(agent_name),
                                            registry.MakeEnvironment<S, A>(environment_name), std::move(config));
}

std::string NamesOf(const std::vector<ComponentInfo>& infos) {
  std::string names;
  for (const auto& info : infos) names += (names.empty() ? "" : ", ") + info.name;
  return names.empty() ? "none" : names;
}

std::string TypesOf(const std::vector<ComponentInfo>& infos) {
  std::string types;
  for (const auto& info : infos) types += (types.empty() ? "" : " or ") + info.problem_type.Name();
  return types;
}

void RequireFound(ComponentKind kind, std::string_view name, const std::vector<ComponentInfo>& found) {
  if (!found.empty()) return;
  const Registry& registry = Registry::Instance();
  const bool agent = kind == ComponentKind::kAgent;
  const std::vector<std::string> names = registry.Names(kind);
  std::string message = std::string("no ") + (agent ? "agent" : "environment") + " '" + std::string(name) + "'";
  if (auto closest = ClosestName(name, names)) message += "; did you mean '" + *closest + "'?";
  std::string list;
  for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
  throw std::invalid_argument(message + " (" + (list.empty() ? std::string("none registered") : list) + ")");
}

}  // namespace

std::unique_ptr<ExperimentRunner> MakeExperiment(std::string_view agent_name, std::string_view environment_name,
                                                 ExperimentConfig config) {
  const Registry& registry = Registry::Instance();
  const auto agents = registry.Find(ComponentKind::kAgent, agent_name);
  const auto environments = registry.Find(ComponentKind::kEnvironment, environment_name);
  RequireFound(ComponentKind::kAgent, agent_name, agents);
  RequireFound(ComponentKind::kEnvironment, environment_name, environments);
  std::vector<ProblemType> shared;
  for (const auto& environment : environments)
    for (const auto& agent : agents)
      if (agent.problem_type == environment.problem_type &&
          (!config.problem_type || *config.problem_type == agent.problem_type))
        shared.push_back(agent.problem_type);
  if (shared.size() > 1) {
    std::string choices;
    for (const ProblemType& type : shared) choices += (choices.empty() ? "" : ", ") + type.FlagName();
    throw std::invalid_argument("agent '" + std::string(agent_name) + "' and environment '" +
                                std::string(environment_name) + "' both exist for several problem types (" + choices +
                                "); choose one with --problem-type");
  }
  if (shared.size() == 1) {
    const ProblemType type = shared.front();
    if (type == ProblemTypeOf<int, int>()) return MakeTyped<int, int>(agent_name, environment_name, std::move(config));
    if (type == ProblemTypeOf<double, int>()) return MakeTyped<double, int>(agent_name, environment_name, std::move(config));
    return MakeTyped<double, double>(agent_name, environment_name, std::move(config));
  }
  if (config.problem_type)
    throw std::invalid_argument("agent '" + std::string(agent_name) + "' and environment '" +
                                std::string(environment_name) + "' do not both exist for " + config.problem_type->Name() +
                                " (--problem-type " + config.problem_type->FlagName() + "); agent: " + TypesOf(agents) +
                                ", environment: " + TypesOf(environments));
  std::vector<ComponentInfo> fitting;
  for (const auto& environment : environments)
    for (auto& info : registry.Agents(environment.problem_type)) fitting.push_back(std::move(info));
  throw std::invalid_argument("agent '" + std::string(agent_name) + "' is for " + TypesOf(agents) +
                              " problems but environment '" + std::string(environment_name) + "' is " +
                              TypesOf(environments) + "; agents that fit " + std::string(environment_name) + ": " +
                              NamesOf(fitting));
}

}  // namespace rlbridge
