// RL-Glue Task Spec 3.0 ("VERSION RL-Glue-3.0 ..."): a typed value, a parser and a canonical
// emitter. Pure functions, no I/O. The language and the reference parsers' behaviour are described
// in shared/reference/TASKSPEC.md; the parser follows the reference C parser's accepted grammar
// except where a comment at the decision in taskspec.cc says otherwise.
//
//   auto parsed = taskspec::Parse(text);
//   if (auto* spec = std::get_if<taskspec::TaskSpec>(&parsed)) { ... spec->NumIntObservations() ... }
//   else if (std::get_if<taskspec::NotTaskSpec3>(&parsed)) { /* another format: pass it on */ }
//   else { log(std::get<taskspec::ParseError>(parsed).Message()); }
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace rlbridge::taskspec {

// One end of a range: a number, or one of the spec's special words. NEGINF is only valid as a
// minimum and POSINF only as a maximum (Validate and Parse enforce that, TASKSPEC.md "Template").
template <typename T>
class Bound {
 public:
  enum class Kind : std::uint8_t { kValue, kNegInf, kPosInf, kUnspec };

  // Implicit so that ranges read like the spec text: Range<int>{0, 1}.
  constexpr Bound(T value = T{}) : kind_(Kind::kValue), value_(value) {}  // NOLINT
  static constexpr Bound NegInf() { return Bound(Kind::kNegInf); }
  static constexpr Bound PosInf() { return Bound(Kind::kPosInf); }
  static constexpr Bound Unspec() { return Bound(Kind::kUnspec); }

  constexpr Kind kind() const { return kind_; }
  constexpr bool is_value() const { return kind_ == Kind::kValue; }
  // The number; T{} for the special words.
  constexpr T value() const { return value_; }

  // Special words compare by kind alone, numbers by value.
  friend constexpr bool operator==(const Bound& a, const Bound& b) {
    return a.kind_ == b.kind_ && (a.kind_ != Kind::kValue || a.value_ == b.value_);
  }

 private:
  constexpr explicit Bound(Kind kind) : kind_(kind), value_(T{}) {}
  Kind kind_;
  T value_;
};

// The bounds of one dimension, or of the reward.
template <typename T>
struct Range {
  Bound<T> min;
  Bound<T> max;
  friend bool operator==(const Range&, const Range&) = default;
};

// A range tuple as written: `(k min max)` = k consecutive dimensions sharing `range`;
// `(min max)` has repeat_count 1.
template <typename T>
struct RepeatedRange {
  std::int32_t repeat_count = 1;
  Range<T> range;
  friend bool operator==(const RepeatedRange&, const RepeatedRange&) = default;
};

using IntBound = Bound<std::int32_t>;  // ints are int32 on the wire (PROTOCOL.md §5)
using DoubleBound = Bound<double>;
using IntRange = Range<std::int32_t>;
using DoubleRange = Range<double>;

// OBSERVATIONS or ACTIONS: the tuples as written, plus per-dimension views (repeats expanded).
struct Space {
  std::vector<RepeatedRange<std::int32_t>> ints;
  std::vector<RepeatedRange<double>> doubles;
  std::int32_t char_count = 0;

  std::size_t NumIntDimensions() const;
  std::size_t NumDoubleDimensions() const;
  // Dimension i with repeat counts expanded; throws std::out_of_range when i >= the count.
  IntRange IntDimension(std::size_t i) const;
  DoubleRange DoubleDimension(std::size_t i) const;

  friend bool operator==(const Space&, const Space&) = default;
};

// The C parser's classification of the problem-type word (case-sensitive: `Episodic` is kOther).
enum class ProblemKind : std::uint8_t { kEpisodic, kContinuing, kOther };

struct TaskSpec {
  // The only version this type describes; any other VERSION parses as NotTaskSpec3.
  static constexpr std::string_view kVersion = "RL-Glue-3.0";

  std::string problem_type = "episodic";  // kept verbatim, one word
  double discount_factor = 1.0;           // in [0, 1]
  Space observations;
  Space actions;
  DoubleRange reward = {DoubleBound::Unspec(), DoubleBound::Unspec()};
  // nullopt: no extra text (nothing after EXTRA, or no EXTRA at all). Otherwise the text
  // verbatim (inner and trailing spaces kept); it is never empty and never starts with
  // whitespace, because the parser skips the separator.
  std::optional<std::string> extra;

  ProblemKind problem_kind() const;

  std::size_t NumIntObservations() const { return observations.NumIntDimensions(); }
  std::size_t NumDoubleObservations() const { return observations.NumDoubleDimensions(); }
  std::size_t NumIntActions() const { return actions.NumIntDimensions(); }
  std::size_t NumDoubleActions() const { return actions.NumDoubleDimensions(); }
  IntRange IntObservation(std::size_t i) const { return observations.IntDimension(i); }
  DoubleRange DoubleObservation(std::size_t i) const { return observations.DoubleDimension(i); }
  IntRange IntAction(std::size_t i) const { return actions.IntDimension(i); }
  DoubleRange DoubleAction(std::size_t i) const { return actions.DoubleDimension(i); }
  std::int32_t ObservationCharCount() const { return observations.char_count; }
  std::int32_t ActionCharCount() const { return actions.char_count; }

  friend bool operator==(const TaskSpec&, const TaskSpec&) = default;
};

// A string that is not a Task Spec 3.0: no leading VERSION keyword (the pre-3.0 colon formats
// `2:e:...`, the codec test environments' "sample task spec", ""), or a VERSION other than
// RL-Glue-3.0. Callers pass `text` on untouched.
struct NotTaskSpec3 {
  std::string text;                    // the whole input, verbatim
  std::optional<std::string> version;  // the word after VERSION, when there is one
  friend bool operator==(const NotTaskSpec3&, const NotTaskSpec3&) = default;
};

// A string that declares VERSION RL-Glue-3.0 but does not follow the grammar.
struct ParseError {
  std::size_t byte = 0;  // 0-based offset into the input where the problem starts
  std::string expected;  // e.g. "')' closing the range started at byte 49"
  std::string found;     // e.g. "'X'" or "end of input"
  // "at byte 57: expected ')' closing the range started at byte 49, got 'X'"
  std::string Message() const;
  friend bool operator==(const ParseError&, const ParseError&) = default;
};

using ParseResult = std::variant<TaskSpec, NotTaskSpec3, ParseError>;

// Never throws (allocation failure aside). Every TaskSpec it returns passes Validate.
ParseResult Parse(std::string_view text);

// nullopt when `spec` can be emitted and parsed back to an equal value; otherwise what is wrong,
// e.g. "observations: int range 2 has repeat count 0 (must be >= 1)".
std::optional<std::string> Validate(const TaskSpec& spec);

// Canonical form: one space between tokens, numbers in their shortest round-trip form, repeat
// count only when > 1, INTS / DOUBLES / CHARCOUNT only when non-empty, always EXTRA.
// For every spec that Validate accepts, Parse(Emit(spec)) == spec.
std::string Emit(const TaskSpec& spec);

}  // namespace rlbridge::taskspec
