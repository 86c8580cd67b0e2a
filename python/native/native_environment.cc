#include "python/native/native_environment.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/parameter.h"
#include "core/registry.h"

namespace rlbridge::python {
namespace {

template <class T>
std::vector<Bound> BoundsOf(const SpaceDescription<T>& space) {
  std::vector<Bound> bounds;
  for (const auto& dimension : space.dimensions) {
    Bound bound;
    if (dimension.min) bound.min = static_cast<double>(*dimension.min);
    if (dimension.max) bound.max = static_cast<double>(*dimension.max);
    bounds.push_back(bound);
  }
  return bounds;
}

std::string FormatBound(const Bound& bound) {
  return (bound.min ? "[" + parameter_text::Format(*bound.min) : std::string("(-inf")) + ", " +
         (bound.max ? parameter_text::Format(*bound.max) + "]" : std::string("inf)"));
}

// Python's int64 and double elements; the environment's int or double.
template <class T>
using Wide = std::conditional_t<std::is_same_v<T, int>, std::int64_t, double>;

template <class S, class A>
class TypedEnvironment final : public NativeEnvironment {
 public:
  TypedEnvironment(std::string name, std::unique_ptr<rlbridge::Environment<S, A>> environment, NativeSpaces spaces)
      : NativeEnvironment(std::move(name), std::move(spaces)), environment_(std::move(environment)) {
    action_.Resize(Spaces().action.size());
  }

  Component& Environment() override { return *environment_; }

  void Reset(void* observation) override {
    environment_->StartEpisode();
    Write(environment_->CurrentState(), observation);
  }

  double Step(const void* action, void* observation, bool& terminal) override {
    const auto* elements = static_cast<const Wide<A>*>(action);
    for (std::size_t i = 0; i < action_.Dimensionality(); ++i) action_[i] = static_cast<A>(elements[i]);
    const double reward = environment_->PerformAction(action_);
    const State<S>& state = environment_->CurrentState();
    Write(state, observation);
    terminal = state.IsTerminal();
    return reward;
  }

  void CheckAction(const void* action) const override {
    const auto* elements = static_cast<const Wide<A>*>(action);
    const auto& bounds = Spaces().action;
    for (std::size_t i = 0; i < bounds.size(); ++i) {
      const double value = static_cast<double>(elements[i]);
      if (std::isnan(value))
        throw std::invalid_argument(Name() + ": action element " + std::to_string(i) + " is NaN");
      if ((bounds[i].min && value < *bounds[i].min) || (bounds[i].max && value > *bounds[i].max))
        throw std::invalid_argument(Name() + ": action element " + std::to_string(i) + " = " +
                                    parameter_text::Format(value) + " is outside the action space's " +
                                    FormatBound(bounds[i]));
    }
  }

 private:
  void Write(const State<S>& state, void* observation) const {
    auto* out = static_cast<Wide<S>*>(observation);
    const auto values = state.Values();
    if (values.size() != Spaces().observation.size())
      throw std::runtime_error(Name() + " returned a state of " + std::to_string(values.size()) +
                               " dimensions; its description has " + std::to_string(Spaces().observation.size()));
    for (std::size_t i = 0; i < values.size(); ++i) out[i] = static_cast<Wide<S>>(values[i]);
  }

  std::unique_ptr<rlbridge::Environment<S, A>> environment_;
  Action<A> action_;
};

template <class S, class A>
std::unique_ptr<NativeEnvironment> MakeTyped(const std::string& name,
                                             const std::map<std::string, std::string>& parameters) {
  auto environment = Registry::Instance().MakeEnvironment<S, A>(name);
  for (const auto& [path, value] : parameters) {
    ParameterBase& parameter = environment->Parameters().Resolve(path, name);
    try {
      parameter.SetText(value);
    } catch (const ParameterError& error) {
      throw ParameterError("environment." + path + ": " + error.what());
    }
  }
  environment->ParametersChanged();
  const EnvironmentDescription<S, A> description = environment->Description();
  NativeSpaces spaces{ProblemTypeOf<S, A>(), BoundsOf(description.state), BoundsOf(description.action),
                      {description.reward.min, description.reward.max}, description.discount};
  return std::make_unique<TypedEnvironment<S, A>>(name, std::move(environment), std::move(spaces));
}

}  // namespace

std::unique_ptr<NativeEnvironment> NativeEnvironment::Make(const std::string& name,
                                                           const std::map<std::string, std::string>& parameters) {
  const auto found = Registry::Instance().Find(ComponentKind::kEnvironment, name);
  if (found.empty()) {
    const auto names = Registry::Instance().Names(ComponentKind::kEnvironment);
    std::string message = "no environment '" + name + "'";
    if (auto closest = ClosestName(name, names)) message += "; did you mean '" + *closest + "'?";
    std::string list;
    for (const auto& valid : names) list += (list.empty() ? "" : ", ") + valid;
    throw std::invalid_argument(message + " (" + list + ")");
  }
  const ProblemType type = found.front().problem_type;
  if (type == ProblemTypeOf<int, int>()) return MakeTyped<int, int>(name, parameters);
  if (type == ProblemTypeOf<double, int>()) return MakeTyped<double, int>(name, parameters);
  if (type == ProblemTypeOf<double, double>()) return MakeTyped<double, double>(name, parameters);
  throw std::invalid_argument(name + ": problem type " + type.Name() + " has no Python face");
}

void NativeEnvironment::Seed(std::uint64_t seed) {
  rng_ = std::make_unique<SeededRng>(seed, "environment");
  Environment().BindRng(*rng_);
  // The seeding hook of environments that reproduce a Gymnasium one (the classic control ones): an
  // int parameter gymnasium_seed seeds their starts as Gymnasium's reset(seed=s) does. It applies a
  // value that differs from the last one, so -1 first makes reset(seed=s) twice start alike.
  ParameterBase* hook = Environment().Parameters().Find("gymnasium_seed");
  if (hook && hook->TypeName() == "int" && seed <= static_cast<std::uint64_t>(std::numeric_limits<int>::max())) {
    hook->SetText("-1");
    Environment().ParametersChanged();
    hook->SetText(std::to_string(seed));
    Environment().ParametersChanged();
  }
}

std::vector<std::pair<std::string, std::optional<double>>> NativeEnvironment::Reported() const {
  std::vector<std::pair<std::string, std::optional<double>>> values;
  auto& self = const_cast<NativeEnvironment&>(*this);
  for (const ReportedValue& value : self.Environment().Reported().All()) values.emplace_back(value.name, value.read());
  return values;
}

}  // namespace rlbridge::python
