#include "python/native/native_agent.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/parameter.h"
#include "core/registry.h"

namespace rlbridge::python {
namespace {

template <class T>
using Wide = std::conditional_t<std::is_same_v<T, int>, std::int64_t, double>;

template <class T>
SpaceDescription<T> SpaceFrom(const std::vector<Bound>& bounds, const char* what) {
  SpaceDescription<T> space;
  for (std::size_t i = 0; i < bounds.size(); ++i) {
    DimensionDescription<T> dimension;
    for (auto [from, to] : {std::pair{&bounds[i].min, &dimension.min}, std::pair{&bounds[i].max, &dimension.max}}) {
      if (!*from) continue;
      if constexpr (std::is_same_v<T, int>) {
        const double value = **from;
        if (value != std::floor(value) || value < std::numeric_limits<int>::min() ||
            value > std::numeric_limits<int>::max())
          throw std::invalid_argument(std::string(what) + " dimension " + std::to_string(i) + ": bound " +
                                      parameter_text::Format(value) + " is not a 32-bit int");
        *to = static_cast<int>(value);
      } else {
        *to = **from;
      }
    }
    space.dimensions.push_back(dimension);
  }
  return space;
}

// Throws naming the element: NaN anywhere, outside the bounds for int elements (an index into a
// table) and, with `all_bounds`, for double ones too (actions; observations of a Box may stray).
template <class T>
void Check(const Wide<T>* elements, const std::vector<Bound>& bounds, bool all_bounds, const std::string& who,
           const char* what) {
  for (std::size_t i = 0; i < bounds.size(); ++i) {
    const double value = static_cast<double>(elements[i]);
    if (std::isnan(value)) throw std::invalid_argument(who + ": " + what + " element " + std::to_string(i) + " is NaN");
    if (!all_bounds && !std::is_same_v<T, int>) continue;
    if ((bounds[i].min && value < *bounds[i].min) || (bounds[i].max && value > *bounds[i].max))
      throw std::invalid_argument(who + ": " + what + " element " + std::to_string(i) + " = " +
                                  parameter_text::Format(value) + " is outside [" +
                                  (bounds[i].min ? parameter_text::Format(*bounds[i].min) : "-inf") + ", " +
                                  (bounds[i].max ? parameter_text::Format(*bounds[i].max) : "inf") + "]");
  }
}

template <class S, class A>
class TypedAgent final : public NativeAgent {
 public:
  TypedAgent(std::string name, std::unique_ptr<rlbridge::Agent<S, A>> agent, DescriptionOfSpaces spaces,
             std::uint64_t seed)
      : NativeAgent(std::move(name), std::move(spaces), seed), agent_(std::move(agent)) {
    agent_->BindRng(AgentRng());
    state_.Resize(Spaces().observation.size());
    sample_.previous_state.Resize(Spaces().observation.size());
    sample_.current_state.Resize(Spaces().observation.size());
    sample_.action.Resize(Spaces().action.size());
    try {
      agent_->ExperimentStarted(DescriptionFrom<S, A>(Spaces()));
    } catch (const std::runtime_error& error) {  // the description does not suit the agent: bad input
      throw std::invalid_argument(error.what());
    }
  }

  Component& Agent() override { return *agent_; }

  void EpisodeStarted(const void* observation) override { agent_->EpisodeStarted(Read(observation, state_)); }
  void GetActionWhenLearning(const void* observation, void* action) override {
    Write(agent_->GetActionWhenLearning(Read(observation, state_)), action);
  }
  void Learn(const void* observation, const void* action, double reward, const void* next_observation,
             bool terminated) override {
    if (std::isnan(reward)) throw std::invalid_argument(Name() + ": learn(): reward is NaN");
    Read(observation, sample_.previous_state);
    Read(next_observation, sample_.current_state);
    sample_.current_state.SetTerminal(terminated);
    const auto* elements = static_cast<const Wide<A>*>(action);
    Check<A>(elements, Spaces().action, true, Name(), "action");
    for (std::size_t i = 0; i < sample_.action.Dimensionality(); ++i) sample_.action[i] = static_cast<A>(elements[i]);
    sample_.reward = reward;
    agent_->Learn(sample_);
  }
  void EpisodeEnded() override { agent_->EpisodeEnded(); }
  void ExperimentEnded() override { agent_->ExperimentEnded(); }
  void GetActionWhenNotLearning(const void* observation, void* action) override {
    Write(agent_->GetActionWhenNotLearning(Read(observation, state_)), action);
  }

 private:
  const State<S>& Read(const void* observation, State<S>& state) const {
    const auto* elements = static_cast<const Wide<S>*>(observation);
    Check<S>(elements, Spaces().observation, false, Name(), "observation");
    for (std::size_t i = 0; i < state.Dimensionality(); ++i) state[i] = static_cast<S>(elements[i]);
    state.SetTerminal(false);
    return state;
  }
  void Write(const Action<A>& action, void* out) const {
    if (action.Dimensionality() != Spaces().action.size())
      throw std::runtime_error(Name() + " returned an action of " + std::to_string(action.Dimensionality()) +
                               " dimensions; the action space has " + std::to_string(Spaces().action.size()));
    auto* elements = static_cast<Wide<A>*>(out);
    for (std::size_t i = 0; i < action.Dimensionality(); ++i) elements[i] = static_cast<Wide<A>>(action[i]);
  }

  std::unique_ptr<rlbridge::Agent<S, A>> agent_;
  State<S> state_;
  Sample<S, A> sample_;
};

template <class S, class A>
std::unique_ptr<NativeAgent> MakeTyped(const std::string& name, const DescriptionOfSpaces& spaces,
                                       const std::map<std::string, std::string>& parameters, std::uint64_t seed) {
  std::unique_ptr<Component> component = MakeAgentFor(name, spaces.problem_type);
  ApplyAgentParameters(*component, name, parameters);
  std::unique_ptr<rlbridge::Agent<S, A>> agent(static_cast<rlbridge::Agent<S, A>*>(component.release()));
  return std::make_unique<TypedAgent<S, A>>(name, std::move(agent), spaces, seed);
}

}  // namespace

template <class S, class A>
EnvironmentDescription<S, A> DescriptionFrom(const DescriptionOfSpaces& spaces) {
  EnvironmentDescription<S, A> description;
  description.state = SpaceFrom<S>(spaces.observation, "observation");
  for (std::size_t i = 0; i < spaces.observation_stats.size() && i < description.state.dimensions.size(); ++i) {
    description.state.dimensions[i].average = spaces.observation_stats[i].first;
    description.state.dimensions[i].standard_deviation = spaces.observation_stats[i].second;
  }
  description.action = SpaceFrom<A>(spaces.action, "action");
  description.reward.min = spaces.reward.min;
  description.reward.max = spaces.reward.max;
  description.discount = spaces.discount;
  return description;
}

template EnvironmentDescription<int, int> DescriptionFrom<int, int>(const DescriptionOfSpaces&);
template EnvironmentDescription<double, int> DescriptionFrom<double, int>(const DescriptionOfSpaces&);
template EnvironmentDescription<double, double> DescriptionFrom<double, double>(const DescriptionOfSpaces&);

std::unique_ptr<Component> MakeAgentFor(const std::string& name, ProblemType problem_type) {
  const Registry& registry = Registry::Instance();
  const auto found = registry.Find(ComponentKind::kAgent, name);
  if (found.empty()) {
    const auto names = registry.Names(ComponentKind::kAgent);
    std::string message = "no agent '" + name + "'";
    if (auto closest = ClosestName(name, names)) message += "; did you mean '" + *closest + "'?";
    std::string list;
    for (const auto& valid : names) list += (list.empty() ? "" : ", ") + valid;
    throw std::invalid_argument(message + " (" + list + ")");
  }
  std::string types;
  for (const ComponentInfo& info : found) {
    if (info.problem_type == problem_type) return registry.Make(ComponentKind::kAgent, name, problem_type);
    types += (types.empty() ? "" : ", ") + info.problem_type.FlagName();
  }
  std::string fitting;
  for (const ComponentInfo& info : registry.Agents(problem_type)) fitting += (fitting.empty() ? "" : ", ") + info.name;
  throw std::invalid_argument("agent '" + name + "' exists for " + types + " problems, but these spaces make a " +
                              problem_type.FlagName() + " problem; agents for it: " + fitting);
}

void ApplyAgentParameters(Component& agent, const std::string& name,
                          const std::map<std::string, std::string>& parameters) {
  for (const auto& [path, value] : parameters) {
    ParameterBase& parameter = agent.Parameters().Resolve(path, name);
    try {
      parameter.SetText(value);
    } catch (const ParameterError& error) {
      throw ParameterError("agent." + path + ": " + error.what());
    }
  }
  agent.ParametersChanged();
}

std::unique_ptr<NativeAgent> NativeAgent::Make(const std::string& name, const DescriptionOfSpaces& spaces,
                                               const std::map<std::string, std::string>& parameters,
                                               std::uint64_t seed) {
  const ProblemType type = spaces.problem_type;
  if (type == ProblemTypeOf<int, int>()) return MakeTyped<int, int>(name, spaces, parameters, seed);
  if (type == ProblemTypeOf<double, int>()) return MakeTyped<double, int>(name, spaces, parameters, seed);
  if (type == ProblemTypeOf<double, double>()) return MakeTyped<double, double>(name, spaces, parameters, seed);
  throw std::invalid_argument(name + ": problem type " + type.Name() + " has no agents");
}

std::vector<std::pair<std::string, std::optional<double>>> NativeAgent::Reported() {
  std::vector<std::pair<std::string, std::optional<double>>> values;
  for (const ReportedValue& value : Agent().Reported().All()) values.emplace_back(value.name, value.read());
  return values;
}

}  // namespace rlbridge::python
