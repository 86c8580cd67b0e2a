#include "proxies/description_taskspec.h"

#include <array>
#include <charconv>
#include <cmath>
#include <limits>
#include <type_traits>
#include <variant>
#include <vector>

namespace rlbridge::proxies {
namespace {

using taskspec::Bound;
using taskspec::RepeatedRange;

// The task spec's element type for a native one: ints are int32 on the wire (PROTOCOL.md §3).
template <class T>
using SpecElement = std::conditional_t<std::is_same_v<T, int>, std::int32_t, double>;

template <class T>
Bound<SpecElement<T>> SpecBound(const std::optional<T>& bound, bool is_min, const std::string& where) {
  using B = Bound<SpecElement<T>>;
  if (!bound) return B::Unspec();
  if constexpr (std::is_same_v<T, double>) {
    if (std::isnan(*bound)) throw std::invalid_argument(where + " is NaN");
    if (std::isinf(*bound)) {
      if ((*bound < 0) != is_min)
        throw std::invalid_argument(where + " is " + (*bound < 0 ? "-inf" : "+inf") + ", which no range can have");
      return is_min ? B::NegInf() : B::PosInf();
    }
  }
  return B(static_cast<SpecElement<T>>(*bound));
}

template <class T>
std::optional<T> NativeBound(const Bound<SpecElement<T>>& bound) {
  switch (bound.kind()) {
    case Bound<SpecElement<T>>::Kind::kValue: return static_cast<T>(bound.value());
    case Bound<SpecElement<T>>::Kind::kNegInf:
      if constexpr (std::is_same_v<T, double>) return -std::numeric_limits<double>::infinity();
      return std::nullopt;
    case Bound<SpecElement<T>>::Kind::kPosInf:
      if constexpr (std::is_same_v<T, double>) return std::numeric_limits<double>::infinity();
      return std::nullopt;
    case Bound<SpecElement<T>>::Kind::kUnspec: return std::nullopt;
  }
  return std::nullopt;
}

// Consecutive equal ranges become one (k min max) tuple; Parse expands them again.
template <class T>
std::vector<RepeatedRange<SpecElement<T>>> SpecRanges(const SpaceDescription<T>& space, const char* what) {
  std::vector<RepeatedRange<SpecElement<T>>> ranges;
  for (std::size_t i = 0; i < space.Dimensionality(); ++i) {
    const std::string where = std::string(what) + " dimension " + std::to_string(i);
    const taskspec::Range<SpecElement<T>> range{SpecBound(space.dimensions[i].min, true, where + " minimum"),
                                                SpecBound(space.dimensions[i].max, false, where + " maximum")};
    if (!ranges.empty() && ranges.back().range == range) {
      ++ranges.back().repeat_count;
    } else {
      ranges.push_back({1, range});
    }
  }
  return ranges;
}

template <class T>
void FillSpace(taskspec::Space& space, const SpaceDescription<T>& native, const char* what) {
  if constexpr (std::is_same_v<T, int>) {
    space.ints = SpecRanges(native, what);
  } else {
    space.doubles = SpecRanges(native, what);
  }
}

template <class T>
void FillNative(SpaceDescription<T>& space, const taskspec::Space& from) {
  const std::size_t count = std::is_same_v<T, int> ? from.NumIntDimensions() : from.NumDoubleDimensions();
  space.dimensions.resize(count);
  for (std::size_t i = 0; i < count; ++i) {
    if constexpr (std::is_same_v<T, int>) {
      const taskspec::IntRange range = from.IntDimension(i);
      space.dimensions[i].min = NativeBound<int>(range.min);
      space.dimensions[i].max = NativeBound<int>(range.max);
    } else {
      const taskspec::DoubleRange range = from.DoubleDimension(i);
      space.dimensions[i].min = NativeBound<double>(range.min);
      space.dimensions[i].max = NativeBound<double>(range.max);
    }
  }
}

// An int bound as a bound of a double dimension: here NEGINF and POSINF are real infinities.
std::optional<double> IntBoundAsDouble(const Bound<std::int32_t>& bound) {
  switch (bound.kind()) {
    case Bound<std::int32_t>::Kind::kValue: return static_cast<double>(bound.value());
    case Bound<std::int32_t>::Kind::kNegInf: return -std::numeric_limits<double>::infinity();
    case Bound<std::int32_t>::Kind::kPosInf: return std::numeric_limits<double>::infinity();
    case Bound<std::int32_t>::Kind::kUnspec: return std::nullopt;
  }
  return std::nullopt;
}

// Observations that mix INTS and DOUBLES describe a double state: the int dimensions first, then
// the double ones, the order of the abstract type on the wire (every int32 is exact in a double).
// Native states have one element type, so this is how a (double, ·) agent reads such a task.
template <class T>
void FillNativeState(SpaceDescription<T>& space, const taskspec::Space& from) {
  FillNative(space, from);
  if constexpr (std::is_same_v<T, double>) {
    const std::size_t ints = from.NumIntDimensions();
    if (ints == 0) return;
    std::vector<DimensionDescription<double>> widened(ints);
    for (std::size_t i = 0; i < ints; ++i) {
      const taskspec::IntRange range = from.IntDimension(i);
      widened[i].min = IntBoundAsDouble(range.min);
      widened[i].max = IntBoundAsDouble(range.max);
    }
    space.dimensions.insert(space.dimensions.begin(), widened.begin(), widened.end());
  }
}

// ---- The stats word.

void AppendNumberOrUnknown(std::string& out, const std::optional<double>& value) {
  if (!value) {
    out += '?';
    return;
  }
  std::array<char, 32> buffer{};
  const auto [end, error] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), *value);
  out.append(buffer.data(), error == std::errc{} ? end : buffer.data());
}

template <class T>
void AppendEntry(std::string& out, const DimensionDescription<T>& dimension) {
  AppendNumberOrUnknown(out, dimension.average);
  out += ',';
  AppendNumberOrUnknown(out, dimension.standard_deviation);
}

template <class T>
bool HasStats(const SpaceDescription<T>& space) {
  for (const auto& dimension : space.dimensions)
    if (dimension.average || dimension.standard_deviation) return true;
  return false;
}

template <class T>
void AppendEntries(std::string& out, const SpaceDescription<T>& space) {
  for (std::size_t i = 0; i < space.Dimensionality(); ++i) {
    if (i > 0) out += ';';
    AppendEntry(out, space.dimensions[i]);
  }
}

template <class S, class A>
std::optional<std::string> StatsWord(const EnvironmentDescription<S, A>& description) {
  const auto& reward = description.reward;
  if (!HasStats(description.state) && !HasStats(description.action) && !reward.average &&
      !reward.standard_deviation)
    return std::nullopt;
  std::string word{kStatsExtraKey};
  AppendEntries(word, description.state);
  word += '|';
  AppendEntries(word, description.action);
  word += '|';
  AppendEntry(word, reward);
  return word;
}

std::vector<std::string_view> Split(std::string_view text, char separator) {
  std::vector<std::string_view> parts;
  std::size_t start = 0;
  for (;;) {
    const std::size_t end = text.find(separator, start);
    parts.push_back(text.substr(start, end == std::string_view::npos ? std::string_view::npos : end - start));
    if (end == std::string_view::npos) return parts;
    start = end + 1;
  }
}

struct StatsEntry {
  std::optional<double> average;
  std::optional<double> standard_deviation;
};

struct Stats {
  std::vector<StatsEntry> state, action;
  StatsEntry reward;
};

std::optional<double> ParseNumberOrUnknown(std::string_view text, std::string_view word) {
  if (text == "?") return std::nullopt;
  double value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || error != std::errc{} || end != text.data() + text.size())
    throw TaskSpecMismatch("EXTRA word '" + std::string(word) + "': '" + std::string(text) +
                           "' is neither a number nor '?'");
  return value;
}

StatsEntry ParseEntry(std::string_view text, std::string_view word) {
  const std::vector<std::string_view> pair = Split(text, ',');
  if (pair.size() != 2)
    throw TaskSpecMismatch("EXTRA word '" + std::string(word) + "': entry '" + std::string(text) +
                           "' is not AVERAGE,STD (use '?' for unknown)");
  return {ParseNumberOrUnknown(pair[0], word), ParseNumberOrUnknown(pair[1], word)};
}

std::vector<StatsEntry> ParseEntries(std::string_view text, std::string_view word) {
  std::vector<StatsEntry> entries;
  if (text.empty()) return entries;
  for (std::string_view entry : Split(text, ';')) entries.push_back(ParseEntry(entry, word));
  return entries;
}

Stats ParseStatsWord(std::string_view word) {
  const std::vector<std::string_view> sections = Split(word.substr(kStatsExtraKey.size()), '|');
  if (sections.size() != 3)
    throw TaskSpecMismatch("EXTRA word '" + std::string(word) + "' needs three '|'-separated sections " +
                           "(observations|actions|reward), found " + std::to_string(sections.size()));
  return {ParseEntries(sections[0], word), ParseEntries(sections[1], word), ParseEntry(sections[2], word)};
}

// Finds the stats word among EXTRA's space-separated words and returns it, leaving in `rest` the
// text without it and one separating space, so the other text survives verbatim.
std::optional<std::string_view> TakeStatsWord(std::string_view extra, std::string& rest) {
  std::size_t start = 0;
  while (start < extra.size()) {
    const std::size_t end = std::min(extra.find(' ', start), extra.size());
    const std::string_view word = extra.substr(start, end - start);
    if (word.starts_with(kStatsExtraKey)) {
      const std::string_view before = extra.substr(0, start);
      const std::string_view after = end < extra.size() ? extra.substr(end + 1) : std::string_view();
      rest = std::string(before.empty() ? after : before.substr(0, before.size() - 1));
      if (!before.empty() && !after.empty()) rest += ' ' + std::string(after);
      return word;
    }
    start = end + 1;
  }
  rest = std::string(extra);
  return std::nullopt;
}

template <class T>
void ApplyStats(SpaceDescription<T>& space, const std::vector<StatsEntry>& entries, const char* what,
                std::string_view word) {
  if (entries.size() != space.Dimensionality())
    throw TaskSpecMismatch("EXTRA word '" + std::string(word) + "' has " + std::to_string(entries.size()) + " " +
                           what + " entries, but the spec has " + std::to_string(space.Dimensionality()) + " " +
                           what + " dimensions");
  for (std::size_t i = 0; i < entries.size(); ++i) {
    space.dimensions[i].average = entries[i].average;
    space.dimensions[i].standard_deviation = entries[i].standard_deviation;
  }
}

// ---- Element types.

enum class SpaceKind { kEmpty, kInts, kDoubles, kMixed };

SpaceKind KindOf(const taskspec::Space& space) {
  const bool ints = space.NumIntDimensions() > 0, doubles = space.NumDoubleDimensions() > 0;
  if (ints && doubles) return SpaceKind::kMixed;
  if (ints) return SpaceKind::kInts;
  return doubles ? SpaceKind::kDoubles : SpaceKind::kEmpty;
}

bool Fits(SpaceKind kind, ElementType type) {
  return kind == SpaceKind::kEmpty || (kind == SpaceKind::kInts && type == ElementType::kInt) ||
         (kind == SpaceKind::kDoubles && type == ElementType::kDouble);
}

// States also take mixed observations, as doubles (FillNativeState); actions never mix, since an
// agent's double action could not be split back into the ints and doubles the spec declares.
bool FitsState(SpaceKind kind, ElementType type) {
  return Fits(kind, type) || (kind == SpaceKind::kMixed && type == ElementType::kDouble);
}

std::string Count(std::size_t n, const char* type, const char* noun) {
  return std::to_string(n) + " " + type + " " + noun + (n == 1 ? "" : "s");
}

std::string DescribeSpace(const taskspec::Space& space, const char* noun) {
  const std::size_t ints = space.NumIntDimensions(), doubles = space.NumDoubleDimensions();
  if (ints == 0 && doubles == 0) return std::string("no ") + noun + "s";
  std::string text;
  if (ints > 0) text += Count(ints, "int", noun);
  if (ints > 0 && doubles > 0) text += " + ";
  if (doubles > 0) text += Count(doubles, "double", noun);
  return text;
}

std::optional<ElementType> DefiniteType(SpaceKind kind) {
  if (kind == SpaceKind::kInts) return ElementType::kInt;
  if (kind == SpaceKind::kDoubles) return ElementType::kDouble;
  return std::nullopt;
}

std::optional<ElementType> StateType(SpaceKind kind) {
  return kind == SpaceKind::kMixed ? std::optional(ElementType::kDouble) : DefiniteType(kind);
}

}  // namespace

std::string QuoteTaskSpec(std::string_view text, std::size_t limit) {
  if (text.size() <= limit) return "'" + std::string(text) + "'";
  return "'" + std::string(text.substr(0, limit)) + "...' (" + std::to_string(text.size()) + " bytes)";
}

std::string DescribeShape(const taskspec::TaskSpec& spec) {
  std::string text = DescribeSpace(spec.observations, "observation") + " and " + DescribeSpace(spec.actions, "action");
  const auto state = StateType(KindOf(spec.observations)), action = DefiniteType(KindOf(spec.actions));
  if (state && action) text += ", i.e. " + ProblemType{*state, *action}.Name();
  return text;
}

bool FitsProblemType(const taskspec::TaskSpec& spec, ProblemType problem_type) {
  return FitsState(KindOf(spec.observations), problem_type.state) && Fits(KindOf(spec.actions), problem_type.action);
}

template <class S, class A>
taskspec::TaskSpec TaskSpecFromDescription(const EnvironmentDescription<S, A>& description,
                                           std::optional<std::string> other_extra) {
  if (!(description.discount >= 0 && description.discount <= 1))
    throw std::invalid_argument("discount " + std::to_string(description.discount) + " is outside [0, 1]");
  taskspec::TaskSpec spec;
  spec.problem_type = "episodic";
  spec.discount_factor = description.discount;
  FillSpace(spec.observations, description.state, "state");
  FillSpace(spec.actions, description.action, "action");
  spec.reward = {SpecBound(description.reward.min, true, "reward minimum"),
                 SpecBound(description.reward.max, false, "reward maximum")};

  // EXTRA never starts with whitespace (taskspec::Validate), and an all-space text is no text.
  if (other_extra) {
    other_extra->erase(0, std::min(other_extra->find_first_not_of(" \t\r\n"), other_extra->size()));
    if (other_extra->empty()) other_extra.reset();
  }
  std::optional<std::string> stats = StatsWord(description);
  if (stats && other_extra) {
    spec.extra = *stats + " " + *other_extra;
  } else {
    spec.extra = stats ? stats : other_extra;
  }
  return spec;
}

template <class S, class A>
EnvironmentDescription<S, A> DescriptionFromTaskSpec(const taskspec::TaskSpec& spec, std::string_view who,
                                                     std::optional<std::string>* other_extra) {
  constexpr ProblemType kNeeded = ProblemTypeOf<S, A>();
  if (!FitsProblemType(spec, kNeeded))
    throw TaskSpecMismatch(std::string(who) + " needs " + kNeeded.Name() + " but the task spec has " +
                           DescribeShape(spec));

  EnvironmentDescription<S, A> description;
  description.discount = spec.discount_factor;
  FillNativeState(description.state, spec.observations);
  FillNative(description.action, spec.actions);
  description.reward.min = NativeBound<double>(spec.reward.min);
  description.reward.max = NativeBound<double>(spec.reward.max);

  std::string rest;
  if (spec.extra) {
    if (const std::optional<std::string_view> word = TakeStatsWord(*spec.extra, rest)) {
      const Stats stats = ParseStatsWord(*word);
      ApplyStats(description.state, stats.state, "observation", *word);
      ApplyStats(description.action, stats.action, "action", *word);
      description.reward.average = stats.reward.average;
      description.reward.standard_deviation = stats.reward.standard_deviation;
    }
  }
  if (other_extra) *other_extra = rest.empty() ? std::nullopt : std::optional<std::string>(rest);
  return description;
}

template <class S, class A>
AgentTaskDescription<S, A> DescribeTaskForAgent(std::string_view task_spec_text, std::string_view who) {
  const taskspec::ParseResult parsed = taskspec::Parse(task_spec_text);
  if (const auto* spec = std::get_if<taskspec::TaskSpec>(&parsed))
    return {DescriptionFromTaskSpec<S, A>(*spec, who), true, {}};
  if (const auto* other = std::get_if<taskspec::NotTaskSpec3>(&parsed)) {
    std::string note = "the task spec " + QuoteTaskSpec(task_spec_text) + " is not a Task Spec 3.0 (" +
                       (other->version ? "VERSION " + *other->version : std::string("no VERSION")) +
                       "), so nothing about the environment is known";
    return {EnvironmentDescription<S, A>{}, false, std::move(note)};
  }
  throw TaskSpecMismatch(std::string(who) + " cannot read the task spec " + QuoteTaskSpec(task_spec_text) + ": " +
                         std::get<taskspec::ParseError>(parsed).Message());
}

#define RLBRIDGE_DESCRIPTION_TASKSPEC_INSTANTIATE(S, A)                                                       \
  template taskspec::TaskSpec TaskSpecFromDescription<S, A>(const EnvironmentDescription<S, A>&,             \
                                                            std::optional<std::string>);                     \
  template EnvironmentDescription<S, A> DescriptionFromTaskSpec<S, A>(const taskspec::TaskSpec&, std::string_view, \
                                                                      std::optional<std::string>*);          \
  template AgentTaskDescription<S, A> DescribeTaskForAgent<S, A>(std::string_view, std::string_view);

RLBRIDGE_DESCRIPTION_TASKSPEC_INSTANTIATE(int, int)
RLBRIDGE_DESCRIPTION_TASKSPEC_INSTANTIATE(double, int)
RLBRIDGE_DESCRIPTION_TASKSPEC_INSTANTIATE(double, double)
#undef RLBRIDGE_DESCRIPTION_TASKSPEC_INSTANTIATE

}  // namespace rlbridge::proxies
