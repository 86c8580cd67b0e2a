#include "proxies/serve_environment.h"

#include <algorithm>
#include <stdexcept>

#include "core/rng.h"
#include "proxies/control_messages.h"
#include "proxies/description_taskspec.h"
#include "proxies/wire_values.h"

namespace rlbridge::proxies {

template <class S, class A>
ServedEnvironment<S, A>::ServedEnvironment(std::unique_ptr<Environment<S, A>> environment, std::string name,
                                           std::uint64_t seed)
    : environment_(std::move(environment)), name_(std::move(name)) {
  Reseed(seed);
}

template <class S, class A>
ServedEnvironment<S, A>::~ServedEnvironment() = default;

template <class S, class A>
void ServedEnvironment<S, A>::Reseed(std::uint64_t seed) {
  rng_ = std::make_unique<SeededRng>(seed, "environment");
  environment_->BindRng(*rng_);
}

template <class S, class A>
std::string ServedEnvironment<S, A>::EnvInit() {
  const EnvironmentDescription<S, A> description = environment_->Description();
  action_dimensions_ = description.action.Dimensionality();
  action_.Resize(action_dimensions_);
  try {
    return EmitTaskSpec(description, "rlbridge " + name_);
  } catch (const std::invalid_argument& error) {
    throw std::runtime_error(name_ + "'s description has no task spec: " + error.what());
  }
}

template <class S, class A>
wire::AbstractTypeView ServedEnvironment<S, A>::StateView() const {
  return ViewOfValues<S>(environment_->CurrentState().Values());
}

template <class S, class A>
wire::AbstractTypeView ServedEnvironment<S, A>::EnvStart() {
  environment_->StartEpisode();
  return StateView();
}

template <class S, class A>
client::EnvStepOutcome ServedEnvironment<S, A>::EnvStep(const wire::AbstractType& action) {
  if (!CopyValues<A>(action, action_dimensions_, /*chars_allowed=*/true, action_))
    throw std::runtime_error(name_ + ": kEnvStep action has " + DescribeContents(action) + "; it needs " +
                             DescribeNeed<A>(action_dimensions_) + " (the task spec's actions)");
  const double reward = environment_->PerformAction(action_);
  return {environment_->CurrentState().IsTerminal() ? 1 : 0, reward, StateView()};
}

template <class S, class A>
void ServedEnvironment<S, A>::EnvCleanup() {
  environment_->ExperimentEnded();
}

template <class S, class A>
std::string ServedEnvironment<S, A>::EnvMessage(std::string_view text) {
  const ParsedControlMessage parsed = ParseControlMessage(text);
  switch (parsed.kind) {
    case ParsedControlMessage::Kind::kNotControl: return {};
    case ParsedControlMessage::Kind::kMalformed: return FormatErrorReply(parsed.problem);
    case ParsedControlMessage::Kind::kCommand: break;
  }
  switch (parsed.command.verb) {
    case ControlVerb::kHello: return FormatHelloReply({ControlVerb::kSeed});
    case ControlVerb::kSeed: Reseed(parsed.command.seed); return std::string(kControlOkReply);
    case ControlVerb::kFreezeLearning:
    case ControlVerb::kUnfreezeLearning: break;
  }
  return FormatErrorReply(std::string(VerbName(parsed.command.verb)) + " is for agents; " + name_ +
                          " is an environment");
}

template class ServedEnvironment<int, int>;
template class ServedEnvironment<double, int>;
template class ServedEnvironment<double, double>;

ProblemType ChooseEnvironmentProblemType(const ServeEnvironmentOptions& options) {
  const std::vector<ProblemType> types = RegisteredProblemTypes(ComponentKind::kEnvironment, options.name);
  if (options.problem_type) {
    if (std::find(types.begin(), types.end(), *options.problem_type) == types.end())
      throw std::invalid_argument("environment '" + options.name + "' does not exist for " +
                                  options.problem_type->Name() + " (it exists for " + ProblemTypeList(types) + ")");
    return *options.problem_type;
  }
  if (types.size() > 1)
    throw std::invalid_argument("environment '" + options.name + "' exists for " + ProblemTypeList(types) +
                                "; give --problem-type");
  return types.front();
}

std::unique_ptr<ServedEnvironmentHandler> MakeServedEnvironment(const ServeEnvironmentOptions& options) {
  const ProblemType type = ChooseEnvironmentProblemType(options);
  std::unique_ptr<Component> component =
      MakeConfiguredComponent(ComponentKind::kEnvironment, options.name, type, options.parameters);
  auto typed = [&]<class S, class A>() -> std::unique_ptr<ServedEnvironmentHandler> {
    return std::make_unique<ServedEnvironment<S, A>>(
        std::unique_ptr<Environment<S, A>>(static_cast<Environment<S, A>*>(component.release())), options.name,
        options.seed);
  };
  if (type == ProblemTypeOf<int, int>()) return typed.operator()<int, int>();
  if (type == ProblemTypeOf<double, int>()) return typed.operator()<double, int>();
  return typed.operator()<double, double>();
}

}  // namespace rlbridge::proxies
