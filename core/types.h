// The values that flow between an agent and an environment (COMPONENTS.md §2.2, §2.3): states,
// actions, samples and the descriptions an environment gives of its spaces. A problem type is the
// pair of element types (int or double) of states and actions; only three pairs exist.
#pragma once

#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace rlbridge {

enum class ElementType { kInt, kDouble };

template <class T>
constexpr ElementType ElementTypeOf() {
  static_assert(std::is_same_v<T, int> || std::is_same_v<T, double>, "states and actions hold int or double");
  return std::is_same_v<T, int> ? ElementType::kInt : ElementType::kDouble;
}

struct ProblemType {
  ElementType state;
  ElementType action;
  friend bool operator==(const ProblemType&, const ProblemType&) = default;
  // "(int state, int action)": how errors and `rlbridge list` name it.
  std::string Name() const;
  // "int-int", "double-int", "double-double": how a command line names it (--problem-type).
  std::string FlagName() const;
};

// The inverse of FlagName(); throws std::invalid_argument naming the three choices.
ProblemType ParseProblemType(std::string_view flag_name);

template <class S, class A>
constexpr ProblemType ProblemTypeOf() {
  return {ElementTypeOf<S>(), ElementTypeOf<A>()};
}

// A vector of state or action elements whose storage is kept across CopyFrom calls, so the loop can
// reuse one buffer for every step without allocating.
template <class T>
class ValueVector {
 public:
  ValueVector() = default;
  explicit ValueVector(std::size_t dimensionality) : values_(dimensionality) {}
  ValueVector(std::initializer_list<T> values) : values_(values) {}

  std::size_t Dimensionality() const { return values_.size(); }
  // Keeps capacity when shrinking, so later growth back to the old size does not allocate.
  void Resize(std::size_t dimensionality) { values_.resize(dimensionality); }
  T operator[](std::size_t i) const { return values_[i]; }
  T& operator[](std::size_t i) { return values_[i]; }
  std::span<const T> Values() const { return values_; }
  std::span<T> Values() { return values_; }
  // The one element of a one-dimensional value (a grid cell, a discrete action).
  T SingleValue() const {
    if (values_.size() != 1)
      throw std::logic_error("SingleValue() on a value with " + std::to_string(values_.size()) + " dimensions");
    return values_[0];
  }
  void SetSingleValue(T value) {
    values_.resize(1);
    values_[0] = value;
  }

 protected:
  void CopyValuesFrom(const ValueVector& other) { values_.assign(other.values_.begin(), other.values_.end()); }
  bool ValuesEqual(const ValueVector& other) const { return values_ == other.values_; }

 private:
  std::vector<T> values_;
};

template <class T>
class State : public ValueVector<T> {
 public:
  using ValueVector<T>::ValueVector;
  bool IsTerminal() const { return terminal_; }
  void SetTerminal(bool terminal) { terminal_ = terminal; }
  void CopyFrom(const State& other) {
    this->CopyValuesFrom(other);
    terminal_ = other.terminal_;
  }
  friend bool operator==(const State& a, const State& b) { return a.terminal_ == b.terminal_ && a.ValuesEqual(b); }

 private:
  bool terminal_ = false;
};

template <class T>
class Action : public ValueVector<T> {
 public:
  using ValueVector<T>::ValueVector;
  void CopyFrom(const Action& other) { this->CopyValuesFrom(other); }
  friend bool operator==(const Action& a, const Action& b) { return a.ValuesEqual(b); }
};

// One transition as the agent's Learn sees it. A step that made the episode terminal has
// current_state.IsTerminal(); an episode cut by a step limit ends without that flag.
template <class S, class A>
struct Sample {
  State<S> previous_state;
  Action<A> action;
  State<S> current_state;
  double reward = 0;
  bool IsTerminal() const { return current_state.IsTerminal(); }
};

// What is known about one dimension; every field may be unknown.
template <class T>
struct DimensionDescription {
  // Default member initialisers let `{.min = 0, .max = 3}` leave the rest unknown without warnings.
  std::optional<T> min = std::nullopt;
  std::optional<T> max = std::nullopt;
  std::optional<double> average = std::nullopt;
  std::optional<double> standard_deviation = std::nullopt;
};

template <class T>
struct SpaceDescription {
  std::vector<DimensionDescription<T>> dimensions;

  std::size_t Dimensionality() const { return dimensions.size(); }
  // Bounds that a component cannot work without; the error names who needed them.
  T Min(std::size_t i, const std::string& who) const { return Require(dimensions.at(i).min, i, "minimum", who); }
  T Max(std::size_t i, const std::string& who) const { return Require(dimensions.at(i).max, i, "maximum", who); }
  // A discrete dimension holds the ints min..max inclusive (COMPONENTS.md §2.3); counted in 64 bits,
  // since a full int32 range holds 2^32 values.
  std::int64_t Count(std::size_t i, const std::string& who) const
    requires std::is_same_v<T, int>
  {
    return static_cast<std::int64_t>(Max(i, who)) - Min(i, who) + 1;
  }

 private:
  static T Require(const std::optional<T>& bound, std::size_t i, const char* what, const std::string& who) {
    if (!bound)
      throw std::runtime_error(who + " needs the " + what + " of dimension " + std::to_string(i) +
                               ", which the environment does not describe");
    return *bound;
  }
};

template <class S, class A>
struct EnvironmentDescription {
  SpaceDescription<S> state;
  SpaceDescription<A> action;
  DimensionDescription<double> reward;
  double discount = 1;
};

}  // namespace rlbridge
