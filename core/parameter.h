// Parameters declared next to the fields they configure (dotRL's [Parameter], COMPONENTS.md §2.5),
// as a declaration instead of reflection:
//
//   Parameter<double> epsilon_{this, "epsilon", 0.1, {0, 0.5}, "exploration rate of epsilon-greedy"};
//
// The member registers itself with the Parametrized object it is declared in (`this`), so the list
// of parameters can never drift from the fields. Values travel as strings ("0.1", "true",
// "boltzmann"), parsed and printed independently of the locale; bounds are inclusive and checked
// on every set, never clamped.
#pragma once

#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

namespace rlbridge {

class Parametrized;

// A bad name or value. The message says what was wrong and what would have been valid.
class ParameterError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// Whether a running experiment may change the value between steps. kBeforeStart is for values other
// components read once at ExperimentStarted (the grid's map sizes the agent's table).
enum class Changeable { kAnyTime, kBeforeStart };

// One row of `rlbridge list`: everything about a parameter as text.
struct ParameterInfo {
  std::string path;           // "epsilon", or "agent.epsilon" when listed from an experiment
  std::string type;           // "double", "int", "bool", "string", "choice"
  std::string value;          // current value
  std::string default_value;  // declared default
  std::string domain;         // "[0, 0.5]", "[0, inf)", "epsilon-greedy|boltzmann", "true|false", "any"
  std::string description;
  Changeable changeable = Changeable::kAnyTime;
};

class ParameterBase {
 public:
  ParameterBase(Parametrized* owner, std::string name, std::string description, Changeable changeable);
  virtual ~ParameterBase() = default;
  ParameterBase(const ParameterBase&) = delete;
  ParameterBase& operator=(const ParameterBase&) = delete;

  const std::string& Name() const { return name_; }
  const std::string& Description() const { return description_; }
  Changeable WhenChangeable() const { return changeable_; }

  virtual std::string_view TypeName() const = 0;
  virtual std::string ValueText() const = 0;
  virtual std::string DefaultText() const = 0;
  virtual std::string DomainText() const = 0;
  // Parses and checks a value without storing it. Reads only the declaration, which never changes
  // after construction, so another thread may call it while the owner runs.
  virtual void Check(std::string_view text) const = 0;
  // Check, then store. Throws ParameterError("'abc' is not a number") and leaves the value unchanged.
  virtual void SetText(std::string_view text) = 0;

 private:
  std::string name_;
  std::string description_;
  Changeable changeable_;
};

template <class T>
struct Bounds {
  std::optional<T> min;
  std::optional<T> max;
};

// Text conversions shared by the typed parameters (parameter.cc).
namespace parameter_text {
std::string Format(double value);
std::string Format(int value);
std::string Format(bool value);
std::string Format(const std::string& value);
double ParseDouble(std::string_view text);
int ParseInt(std::string_view text);
bool ParseBool(std::string_view text);
std::string ParseString(std::string_view text);
template <class T>
std::string FormatBounds(const Bounds<T>& bounds) {
  return (bounds.min ? "[" + Format(*bounds.min) : std::string("(-inf")) + ", " +
         (bounds.max ? Format(*bounds.max) + "]" : std::string("inf)"));
}
}  // namespace parameter_text

// A double, int, bool or string parameter. Numeric ones take bounds ({0, 1}, {0, {}} for no maximum).
template <class T>
class Parameter final : public ParameterBase {
  static_assert(std::is_same_v<T, double> || std::is_same_v<T, int> || std::is_same_v<T, bool> ||
                    std::is_same_v<T, std::string>,
                "Parameter<T> supports double, int, bool and std::string; use Choice<E> for an enum");
  static constexpr bool kNumeric = std::is_same_v<T, double> || std::is_same_v<T, int>;

 public:
  Parameter(Parametrized* owner, std::string name, T default_value, Bounds<T> bounds, std::string description,
            Changeable changeable = Changeable::kAnyTime)
    requires kNumeric
      : ParameterBase(owner, std::move(name), std::move(description), changeable),
        default_(default_value),
        value_(default_value),
        bounds_(bounds) {
    CheckValue(default_value);
  }
  Parameter(Parametrized* owner, std::string name, T default_value, std::string description,
            Changeable changeable = Changeable::kAnyTime)
      : ParameterBase(owner, std::move(name), std::move(description), changeable),
        default_(default_value),
        value_(std::move(default_value)) {}

  const T& Get() const { return value_; }
  operator const T&() const { return value_; }
  void Set(T value) {
    CheckValue(value);
    value_ = std::move(value);
  }

  std::string_view TypeName() const override {
    if constexpr (std::is_same_v<T, double>) return "double";
    if constexpr (std::is_same_v<T, int>) return "int";
    if constexpr (std::is_same_v<T, bool>) return "bool";
    return "string";
  }
  std::string ValueText() const override { return parameter_text::Format(value_); }
  std::string DefaultText() const override { return parameter_text::Format(default_); }
  std::string DomainText() const override {
    if constexpr (kNumeric) return parameter_text::FormatBounds(bounds_);
    if constexpr (std::is_same_v<T, bool>) return "true|false";
    return "any";
  }
  void Check(std::string_view text) const override { CheckValue(Parse(text)); }
  void SetText(std::string_view text) override { Set(Parse(text)); }

 private:
  static T Parse(std::string_view text) {
    if constexpr (std::is_same_v<T, double>) return parameter_text::ParseDouble(text);
    if constexpr (std::is_same_v<T, int>) return parameter_text::ParseInt(text);
    if constexpr (std::is_same_v<T, bool>) return parameter_text::ParseBool(text);
    if constexpr (std::is_same_v<T, std::string>) return parameter_text::ParseString(text);
  }
  void CheckValue(const T& value) const {
    if constexpr (kNumeric) {
      // Written so that NaN fails too.
      bool inside = (!bounds_.min || value >= *bounds_.min) && (!bounds_.max || value <= *bounds_.max);
      if (!inside)
        throw ParameterError(parameter_text::Format(value) + " is outside " + DomainText() + " (" + Description() +
                             ")");
    }
  }

  T default_;
  T value_;
  Bounds<T> bounds_;
};

// An enum chosen by name: Choice<ActionSelection> selection_{this, "action_selection",
// ActionSelection::kEpsilonGreedy, {{"epsilon-greedy", ...}, {"boltzmann", ...}}, "..."}.
template <class E>
class Choice final : public ParameterBase {
 public:
  Choice(Parametrized* owner, std::string name, E default_value, std::vector<std::pair<std::string, E>> options,
         std::string description, Changeable changeable = Changeable::kAnyTime)
      : ParameterBase(owner, std::move(name), std::move(description), changeable),
        options_(std::move(options)),
        default_(default_value),
        value_(default_value) {
    NameOf(default_value);  // the default must be one of the options
  }

  E Get() const { return value_; }
  operator E() const { return value_; }
  void Set(E value) {
    NameOf(value);
    value_ = value;
  }

  std::string_view TypeName() const override { return "choice"; }
  std::string ValueText() const override { return NameOf(value_); }
  std::string DefaultText() const override { return NameOf(default_); }
  std::string DomainText() const override {
    std::string domain;
    for (const auto& [option, value] : options_) domain += (domain.empty() ? "" : "|") + option;
    return domain;
  }
  void Check(std::string_view text) const override { Parse(text); }
  void SetText(std::string_view text) override { value_ = Parse(text); }

 private:
  E Parse(std::string_view text) const {
    for (const auto& [option, value] : options_)
      if (option == text) return value;
    throw ParameterError("'" + std::string(text) + "' is not one of " + DomainText());
  }
  const std::string& NameOf(E value) const {
    for (const auto& [option, option_value] : options_)
      if (option_value == value) return option;
    throw std::logic_error("parameter '" + Name() + "': value is not among its declared options");
  }

  std::vector<std::pair<std::string, E>> options_;
  E default_;
  E value_;
};

// The parameters one object declares, plus the named parameter sets of objects nested in it
// ("policy.temperature"). Holds pointers to members of its owner, so the owner is not copyable.
class ParameterSet {
 public:
  // Called by ParameterBase's constructor; a duplicate name is a programming error.
  void Add(ParameterBase* parameter);
  // Nests another object's parameters under "name.".
  void AddChild(std::string name, Parametrized* child);

  // nullptr if there is no such parameter.
  ParameterBase* Find(std::string_view path) const;
  // Like Find, but throws ParameterError naming the owner, the closest valid name and all valid ones:
  // "no parameter 'alpah' on q-learning; did you mean 'alpha'? (alpha, gamma, epsilon)".
  ParameterBase& Resolve(std::string_view path, std::string_view owner_label) const;
  // Every parameter, nested ones included, with paths prefixed by `prefix` ("agent." or "").
  std::vector<ParameterInfo> Describe(const std::string& prefix = "") const;
  // Copies every value from a set with the same declarations (a fresh instance of the same class).
  void CopyValuesFrom(const ParameterSet& other);
  // The valid paths, nested ones included, in declaration order.
  std::vector<std::string> Paths() const;

 private:
  std::vector<ParameterBase*> parameters_;
  std::vector<std::pair<std::string, Parametrized*>> children_;
};

// Base of anything that declares parameters: components and the experiment itself.
class Parametrized {
 public:
  Parametrized() = default;
  Parametrized(const Parametrized&) = delete;
  Parametrized& operator=(const Parametrized&) = delete;
  ParameterSet& Parameters() { return parameters_; }
  const ParameterSet& Parameters() const { return parameters_; }

 protected:
  ~Parametrized() = default;

 private:
  ParameterSet parameters_;
};

// "did you mean" support: the candidate with the smallest edit distance, if it is close enough.
std::optional<std::string> ClosestName(std::string_view wrong, const std::vector<std::string>& candidates);

}  // namespace rlbridge
