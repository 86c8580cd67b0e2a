#include "codec/taskspec/taskspec.h"

#include <array>
#include <charconv>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <system_error>
#include <type_traits>
#include <utility>

// Section references ("TASKSPEC.md ...") are to shared/reference/TASKSPEC.md, which describes the
// reference C parser (decode_taskspec) and its probes in shared/interop/taskspecs/.

namespace rlbridge::taskspec {
namespace {

// The C parser's keyword scanner skips only ' ', but strtol/strtod skip any C-locale isspace
// character, which is why the Python self-test string with "\n\t\t " before ACTIONS parses there
// (TASKSPEC.md, "Newlines/tabs are not separators ..."; case 11). We accept the whole isspace set
// between all tokens, so the rule is one rule instead of an accident of which call reads next.
constexpr bool IsSeparator(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f';
}

constexpr bool IsParenthesis(char c) { return c == '(' || c == ')'; }

constexpr bool IsAsciiLetter(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }

constexpr char AsciiLower(char c) { return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c; }

// Keywords and the special words are matched case-insensitively, as the C parser's strncasecmp
// does (TASKSPEC.md, first bullet; probe 2: lowercase keywords parse). C's section search only
// finds all-upper or all-lower spellings; we accept any mix, one rule for every keyword.
bool EqualsIgnoringCase(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (AsciiLower(a[i]) != AsciiLower(b[i])) return false;
  }
  return true;
}

// The token as an error message shows it: quoted, control and non-ASCII bytes escaped, cut short.
std::string Quote(std::string_view token) {
  constexpr std::size_t kMaxShown = 40;
  std::string out = "'";
  for (std::size_t i = 0; i < token.size() && i < kMaxShown; ++i) {
    const auto byte = static_cast<unsigned char>(token[i]);
    switch (token[i]) {
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      case '\r': out += "\\r"; break;
      case '\\': out += "\\\\"; break;
      case '\'': out += "\\'"; break;
      default:
        if (byte >= 0x20 && byte < 0x7f) {
          out += token[i];
        } else {
          constexpr std::string_view kHex = "0123456789abcdef";
          out += "\\x";
          out += kHex[byte >> 4];
          out += kHex[byte & 0xf];
        }
    }
  }
  if (token.size() > kMaxShown) out += "...";
  out += "'";
  return out;
}

// strtol(s, &end, 0) over a whole token: [+-]? then 0x/0X hex digits, 0 + octal digits, or
// decimal digits (TASKSPEC.md: "Integers use strtol(…, 0): 0x10 = 16, 010 = 8"; probe 1).
// Returns nullopt when the token is not entirely such a number or does not fit in 64 bits.
std::optional<std::int64_t> ParseInteger(std::string_view token) {
  bool negative = false;
  if (!token.empty() && (token[0] == '+' || token[0] == '-')) {
    negative = token[0] == '-';
    token.remove_prefix(1);
  }
  int base = 10;
  if (token.size() > 2 && token[0] == '0' && (token[1] == 'x' || token[1] == 'X')) {
    base = 16;
    token.remove_prefix(2);
  } else if (token.size() > 1 && token[0] == '0') {
    base = 8;
    token.remove_prefix(1);
  }
  // from_chars on an unsigned type rejects a second sign, so "+-1" and "0x-1" fail here too.
  std::uint64_t magnitude = 0;
  const char* end = token.data() + token.size();
  const auto [stop, error] = std::from_chars(token.data(), end, magnitude, base);
  if (token.empty() || error != std::errc{} || stop != end) return std::nullopt;
  constexpr auto kMaxMagnitude = static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max());
  if (magnitude > kMaxMagnitude + (negative ? 1 : 0)) return std::nullopt;
  if (negative) return magnitude == kMaxMagnitude + 1 ? std::numeric_limits<std::int64_t>::min()
                                                      : -static_cast<std::int64_t>(magnitude);
  return static_cast<std::int64_t>(magnitude);
}

// strtod over a whole token, with from_chars so the C locale's decimal point is irrelevant and the
// token needs no NUL terminator: [+-]? then a decimal or 0x hex float, or inf/infinity
// (TASKSPEC.md: ".07, 1e3, -inf (numeric infinity!) are accepted; tokens starting with a letter
// must be special words" -- so a bare "inf" is rejected, "-inf" and "+inf" are numbers; probe 6).
// Two deliberate differences from strtod, both for values no range can mean:
//  * NaN ("-nan") is rejected: a NaN bound compares unequal to itself and bounds nothing.
//  * A number outside double's range ("1e999", "1e-999") is rejected instead of silently becoming
//    HUGE_VAL or 0 with errno set, which the C parser does not look at.
std::optional<double> ParseReal(std::string_view token) {
  bool negative = false;
  bool signed_token = false;
  if (!token.empty() && (token[0] == '+' || token[0] == '-')) {
    negative = token[0] == '-';
    signed_token = true;
    token.remove_prefix(1);
  }
  if (token.empty() || token[0] == '+' || token[0] == '-') return std::nullopt;
  if (!signed_token && IsAsciiLetter(token[0])) return std::nullopt;
  auto format = std::chars_format::general;
  if (token.size() > 2 && token[0] == '0' && (token[1] == 'x' || token[1] == 'X')) {
    format = std::chars_format::hex;
    token.remove_prefix(2);
    // from_chars in hex mode would accept "0x-1" as "-1"; strtod stops at the 'x'.
    if (token[0] == '+' || token[0] == '-') return std::nullopt;
  }
  double value = 0;
  const char* end = token.data() + token.size();
  const auto [stop, error] = std::from_chars(token.data(), end, value, format);
  if (error != std::errc{} || stop != end || std::isnan(value)) return std::nullopt;
  return negative ? -value : value;
}

constexpr std::int64_t kInt32Min = std::numeric_limits<std::int32_t>::min();
constexpr std::int64_t kInt32Max = std::numeric_limits<std::int32_t>::max();

// The parser: a cursor over the input that records the first error. Each Parse* step returns false
// once an error is recorded, and the caller returns at once, so only the first problem is
// reported (exceptions are not used, so none can escape Parse).
class Parser {
 public:
  explicit Parser(std::string_view text) : text_(text) {}

  ParseResult Run() {
    SkipSeparators();
    // Only a string that starts with VERSION RL-Glue-3.0 can be wrong; anything else is another
    // format to pass on untouched (TASKSPEC.md "Role in the protocol": the task spec is opaque on
    // the wire, and the codec test environments send "sample task spec"). The C parser returns -1
    // for strings without VERSION (the 2:e:... colon formats, "sample task spec"); we report
    // those as NotTaskSpec3 without a version, so callers need not tell them apart from an error.
    if (!EqualsIgnoringCase(PeekWord(), "VERSION")) return NotTaskSpec3{std::string(text_), std::nullopt};
    pos_ += std::string_view("VERSION").size();
    SkipSeparators();
    const std::string_view version = PeekWord();
    if (version.empty()) return NotTaskSpec3{std::string(text_), std::nullopt};
    // The version value is case-sensitive: "rl-glue-3.0" is another version (probe 3).
    if (version != TaskSpec::kVersion) return NotTaskSpec3{std::string(text_), std::string(version)};
    pos_ += version.size();

    TaskSpec spec;
    if (!ParseBody(spec)) return error_;
    return spec;
  }

 private:
  bool ParseBody(TaskSpec& spec) {
    return ExpectSeparatorAfter("the version") && ExpectKeyword("PROBLEMTYPE") && ParseProblemType(spec) &&
           ExpectKeyword("DISCOUNTFACTOR") && ParseDiscountFactor(spec) && ExpectKeyword("OBSERVATIONS") &&
           ParseSpace(spec.observations, "OBSERVATIONS", "ACTIONS") && ExpectKeyword("ACTIONS") &&
           ParseSpace(spec.actions, "ACTIONS", "REWARDS") && ExpectKeyword("REWARDS") && ParseReward(spec) &&
           (AtEnd() || (ConsumeKeyword("EXTRA") && ParseExtra(spec)));
  }

  bool AtEnd() const { return pos_ >= text_.size(); }

  void SkipSeparators() {
    while (!AtEnd() && IsSeparator(text_[pos_])) ++pos_;
  }

  // Up to the next separator: the version and the problem type are free-form words.
  std::string_view PeekWord() const {
    std::size_t end = pos_;
    while (end < text_.size() && !IsSeparator(text_[end])) ++end;
    return text_.substr(pos_, end - pos_);
  }

  // Up to the next separator or parenthesis: keywords, numbers and tuple elements, so that
  // "(0 1)(2 3)" and "( 2 -5 POSINF )" split where the C parser splits them (cases 4, 5).
  std::string_view AtomAt(std::size_t at) const {
    std::size_t end = at;
    while (end < text_.size() && !IsSeparator(text_[end]) && !IsParenthesis(text_[end])) ++end;
    return text_.substr(at, end - at);
  }
  std::string_view PeekAtom() const { return AtomAt(pos_); }

  std::string DescribeAt(std::size_t at) const {
    if (at >= text_.size()) return "end of input";
    const std::string_view atom = AtomAt(at);
    return Quote(atom.empty() ? text_.substr(at, 1) : atom);
  }

  bool Fail(std::size_t at, std::string expected) { return Fail(at, std::move(expected), DescribeAt(at)); }
  bool Fail(std::size_t at, std::string expected, std::string found) {
    error_ = ParseError{at, std::move(expected), std::move(found)};
    return false;
  }

  // The C grammar puts sp+ after every keyword and value outside the range tuples (TASKSPEC.md
  // grammar). At the end of the input the next expectation reports what is missing instead.
  bool ExpectSeparatorAfter(std::string_view what) {
    if (!AtEnd() && !IsSeparator(text_[pos_])) return Fail(pos_, "whitespace after " + std::string(what));
    SkipSeparators();
    return true;
  }

  bool ConsumeKeyword(std::string_view keyword) {
    if (!EqualsIgnoringCase(PeekAtom(), keyword)) return Fail(pos_, std::string(keyword));
    pos_ += keyword.size();
    return true;
  }
  bool ExpectKeyword(std::string_view keyword) { return ConsumeKeyword(keyword) && ExpectSeparatorAfter(keyword); }

  bool ParseProblemType(TaskSpec& spec) {
    const std::string_view word = PeekWord();
    if (word.empty()) return Fail(pos_, "a problem type (episodic, continuing or another word)");
    spec.problem_type = std::string(word);
    pos_ += word.size();
    return ExpectSeparatorAfter("the problem type");
  }

  bool ParseDiscountFactor(TaskSpec& spec) {
    const std::size_t at = pos_;
    const std::string_view token = PeekAtom();
    const std::optional<double> discount = ParseReal(token);
    // Outside [0, 1] is rejected as by the C parser (probe 9: 1.5); Java and Python accept it.
    if (!discount || *discount < 0 || *discount > 1) return Fail(at, "a discount factor in [0, 1]");
    spec.discount_factor = *discount;
    pos_ += token.size();
    return ExpectSeparatorAfter("the discount factor");
  }

  // INTS, DOUBLES and CHARCOUNT in any order, each at most once, until `next_keyword`
  // (TASKSPEC.md "Inside a section INTS / DOUBLES / CHARCOUNT may appear in any order"; probe 8).
  // A repeated INTS (or DOUBLES, CHARCOUNT) is rejected: the C parser finds sections by searching
  // for the first occurrence, so what it would make of a second one is an accident, and merging
  // the two lists would reorder dimensions behind the writer's back.
  bool ParseSpace(Space& space, std::string_view name, std::string_view next_keyword) {
    std::optional<std::size_t> ints_at, doubles_at, charcount_at;
    const auto once = [&](std::optional<std::size_t>& seen_at, std::string_view keyword) {
      if (seen_at) {
        return Fail(pos_, "at most one " + std::string(keyword) + " in " + std::string(name) +
                              " (the first is at byte " + std::to_string(*seen_at) + ")");
      }
      seen_at = pos_;
      pos_ += keyword.size();
      return ExpectSeparatorAfter(keyword);
    };
    while (true) {
      const std::string_view word = PeekAtom();
      if (EqualsIgnoringCase(word, next_keyword)) return true;
      if (EqualsIgnoringCase(word, "INTS")) {
        if (!once(ints_at, "INTS") || !ParseRangeList(space.ints, name)) return false;
      } else if (EqualsIgnoringCase(word, "DOUBLES")) {
        if (!once(doubles_at, "DOUBLES") || !ParseRangeList(space.doubles, name)) return false;
      } else if (EqualsIgnoringCase(word, "CHARCOUNT")) {
        if (!once(charcount_at, "CHARCOUNT") || !ParseCharCount(space)) return false;
      } else {
        // An unknown section word is rejected, as by the C parser (TASKSPEC.md "Rejected").
        return Fail(pos_, "INTS, DOUBLES, CHARCOUNT or " + std::string(next_keyword) + " in " + std::string(name));
      }
    }
  }

  bool ParseCharCount(Space& space) {
    const std::size_t at = pos_;
    const std::string_view token = PeekAtom();
    const std::optional<std::int64_t> count = ParseInteger(token);
    // Negative counts are rejected as by the C parser (probe 10); Python accepts them.
    if (!count || *count < 0 || *count > kInt32Max) return Fail(at, "a char count (an integer >= 0, 32 bits)");
    space.char_count = static_cast<std::int32_t>(*count);
    pos_ += token.size();
    return ExpectSeparatorAfter("the char count");
  }

  // Zero or more tuples; no space is needed between them (case 4: "(0 1)(2 -5 3)").
  template <typename T>
  bool ParseRangeList(std::vector<RepeatedRange<T>>& ranges, std::string_view space_name) {
    while (!AtEnd() && text_[pos_] == '(') {
      RepeatedRange<T> range;
      if (!ParseTuple(range, /*allow_repeat=*/true, space_name)) return false;
      ranges.push_back(range);
      SkipSeparators();
    }
    return true;
  }

  bool ParseReward(TaskSpec& spec) {
    if (AtEnd() || text_[pos_] != '(') return Fail(pos_, "'(' opening the reward range");
    RepeatedRange<double> reward;
    if (!ParseTuple(reward, /*allow_repeat=*/false, "REWARDS")) return false;
    spec.reward = reward.range;
    return ExpectSeparatorAfter("the reward range");
  }

  // "(" [repeat] min max ")" with any whitespace inside (case 5: "( 2 -5 POSINF )").
  //
  // The elements are split first and interpreted by their count afterwards: 2 = (min max),
  // 3 = (repeat min max). This is where we part from the C parser on purpose. C reads the second
  // element of a 3-tuple as if it were a maximum before it knows there is a third, so
  // "(2 NEGINF 5)" is rejected (NEGINF is no maximum) and "(2 UNSPEC 5)" becomes
  // (2 UNSPEC UNSPEC), losing the 5 (TASKSPEC.md "Bugs with repeated tuples"; probes 17-19).
  // The template says (k min max) means k dimensions with that min and max, and the Java and
  // Python parsers read both strings that way; so do we.
  template <typename T>
  bool ParseTuple(RepeatedRange<T>& out, bool allow_repeat, std::string_view space_name) {
    const std::size_t open = pos_;
    const std::size_t max_elements = allow_repeat ? 3 : 2;
    std::array<std::size_t, 3> element_at{};
    std::size_t count = 0;
    ++pos_;
    SkipSeparators();
    while (AtEnd() || text_[pos_] != ')') {
      // 1- and 4-element tuples and a repeat count in REWARDS are rejected, as by the C parser
      // (TASKSPEC.md "Rejected"; probes 12, 16). Python expands a repeat count in REWARDS.
      if (AtEnd() || text_[pos_] == '(' || count == max_elements) {
        if (count < 2) return Fail(pos_, "a bound in the range started at byte " + std::to_string(open));
        return Fail(pos_, "')' closing the range started at byte " + std::to_string(open) +
                              (allow_repeat ? "" : " (REWARDS takes exactly (min max))"));
      }
      element_at[count++] = pos_;
      pos_ += PeekAtom().size();
      SkipSeparators();
    }
    if (count < 2) {
      return Fail(pos_, "two bounds (min max) or three (repeat min max) in the range started at byte " +
                            std::to_string(open));
    }
    ++pos_;  // ')'

    if (count == 3) {
      // Repeat counts are integers >= 1, never special words (TASKSPEC.md grammar; case 17 of
      // taskspec_cases.json, "(0 -0.07 0.07)", is rejected as by C; Java and Python drop it).
      const std::optional<std::int64_t> repeat = ParseInteger(AtomAt(element_at[0]));
      if (!repeat || *repeat < 1 || *repeat > kInt32Max) {
        return Fail(element_at[0], "a repeat count (an integer >= 1, 32 bits) in " + std::string(space_name));
      }
      out.repeat_count = static_cast<std::int32_t>(*repeat);
    }
    return ParseBound(element_at[count - 2], /*is_min=*/true, out.range.min) &&
           ParseBound(element_at[count - 1], /*is_min=*/false, out.range.max);
  }

  // NEGINF only as a minimum, POSINF only as a maximum, UNSPEC as either (TASKSPEC.md template;
  // probe 5: POSINF as a minimum is rejected by C, accepted by Java and Python).
  template <typename T>
  bool ParseBound(std::size_t at, bool is_min, Bound<T>& out) {
    constexpr bool kIsInt = std::is_same_v<T, std::int32_t>;
    const std::string_view token = AtomAt(at);
    const auto fail = [&] {
      return Fail(at, std::string(is_min ? "a minimum" : "a maximum") + " (" +
                          (kIsInt ? "a 32-bit integer" : "a number") + (is_min ? ", NEGINF" : ", POSINF") +
                          " or UNSPEC)");
    };
    if (EqualsIgnoringCase(token, "UNSPEC")) {
      out = Bound<T>::Unspec();
    } else if (EqualsIgnoringCase(token, "NEGINF")) {
      if (!is_min) return fail();
      out = Bound<T>::NegInf();
    } else if (EqualsIgnoringCase(token, "POSINF")) {
      if (is_min) return fail();
      out = Bound<T>::PosInf();
    } else if constexpr (kIsInt) {
      const std::optional<std::int64_t> value = ParseInteger(token);
      if (!value || *value < kInt32Min || *value > kInt32Max) return fail();
      out = static_cast<std::int32_t>(*value);
    } else {
      const std::optional<double> value = ParseReal(token);
      if (!value) return fail();
      out = *value;
    }
    return true;
  }

  // EXTRA ends the grammar; the rest of the input after the separator is the text, verbatim with
  // inner and trailing spaces (probe 13). Nothing, or only whitespace, after EXTRA is "no extra",
  // the C parser's extra_spec = NULL (cases 6, 25).
  //
  // A spec that ends right after the reward range, with no EXTRA at all, is accepted as "no
  // extra". Here we part from the C and Python parsers (probe 7), with the Java parser: the
  // reference C encoder (encode_taskspec) writes exactly that for a spec without extra (cases 6, 8,
  // 25 `encoded`), and so does dotRL's encoder (golden/taskspec_strings.txt), so real environments
  // send such strings and an agent must be able to read them. Anything else where EXTRA belongs
  // is still an error that expects EXTRA.
  bool ParseExtra(TaskSpec& spec) {
    if (AtEnd()) return true;
    if (!ExpectSeparatorAfter("EXTRA")) return false;
    if (!AtEnd()) spec.extra = std::string(text_.substr(pos_));
    return true;
  }

  std::string_view text_;
  std::size_t pos_ = 0;
  ParseError error_;
};

// Shortest text that reads back as the same double. Infinities get an explicit sign because a
// token starting with a letter must be a special word ("inf" is rejected, "+inf" is a number).
void AppendReal(std::string& out, double value) {
  if (std::isinf(value)) {
    out += value > 0 ? "+inf" : "-inf";
    return;
  }
  std::array<char, 32> buffer{};
  const auto [end, error] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  out.append(buffer.data(), error == std::errc{} ? end : buffer.data());
}

void AppendInteger(std::string& out, std::int64_t value) {
  std::array<char, 24> buffer{};
  const auto [end, error] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  out.append(buffer.data(), error == std::errc{} ? end : buffer.data());
}

template <typename T>
void AppendBound(std::string& out, const Bound<T>& bound) {
  switch (bound.kind()) {
    case Bound<T>::Kind::kNegInf: out += "NEGINF"; return;
    case Bound<T>::Kind::kPosInf: out += "POSINF"; return;
    case Bound<T>::Kind::kUnspec: out += "UNSPEC"; return;
    case Bound<T>::Kind::kValue: break;
  }
  if constexpr (std::is_same_v<T, double>) {
    AppendReal(out, bound.value());
  } else {
    AppendInteger(out, bound.value());
  }
}

// "(min max)", or "(k min max)" when the range stands for k > 1 dimensions.
template <typename T>
void AppendRange(std::string& out, const Range<T>& range, std::int32_t repeat_count = 1) {
  out += '(';
  if (repeat_count > 1) {
    AppendInteger(out, repeat_count);
    out += ' ';
  }
  AppendBound(out, range.min);
  out += ' ';
  AppendBound(out, range.max);
  out += ')';
}

template <typename T>
void AppendRangeList(std::string& out, std::string_view keyword, const std::vector<RepeatedRange<T>>& ranges) {
  if (ranges.empty()) return;
  out += keyword;
  for (const RepeatedRange<T>& repeated : ranges) {
    out += ' ';
    AppendRange(out, repeated.range, repeated.repeat_count);
  }
  out += ' ';
}

void AppendSpace(std::string& out, const Space& space) {
  AppendRangeList(out, "INTS", space.ints);
  AppendRangeList(out, "DOUBLES", space.doubles);
  if (space.char_count > 0) {
    out += "CHARCOUNT ";
    AppendInteger(out, space.char_count);
    out += ' ';
  }
}

template <typename T>
std::optional<std::string> FindBadRange(const Range<T>& range) {
  using Kind = typename Bound<T>::Kind;
  if (range.min.kind() == Kind::kPosInf) return "has POSINF as its minimum";
  if (range.max.kind() == Kind::kNegInf) return "has NEGINF as its maximum";
  if constexpr (std::is_same_v<T, double>) {
    if (std::isnan(range.min.value()) || std::isnan(range.max.value())) return "has a NaN bound";
  }
  return std::nullopt;
}

template <typename T>
std::optional<std::string> FindBadRangeList(std::string_view where, const std::vector<RepeatedRange<T>>& ranges) {
  for (std::size_t i = 0; i < ranges.size(); ++i) {
    const std::string which = std::string(where) + " range " + std::to_string(i) + " ";
    if (ranges[i].repeat_count < 1) {
      return which + "has repeat count " + std::to_string(ranges[i].repeat_count) + " (must be >= 1)";
    }
    if (auto problem = FindBadRange(ranges[i].range)) return which + *problem;
  }
  return std::nullopt;
}

std::optional<std::string> FindBadSpace(std::string_view name, const Space& space) {
  if (auto problem = FindBadRangeList(std::string(name) + ": int", space.ints)) return problem;
  if (auto problem = FindBadRangeList(std::string(name) + ": double", space.doubles)) return problem;
  if (space.char_count < 0) return std::string(name) + ": char count " + std::to_string(space.char_count) + " is negative";
  return std::nullopt;
}

template <typename T>
const RepeatedRange<T>& FindDimension(const std::vector<RepeatedRange<T>>& ranges, std::size_t i,
                                     std::string_view kind) {
  std::size_t remaining = i;
  for (const RepeatedRange<T>& repeated : ranges) {
    const auto count = static_cast<std::size_t>(repeated.repeat_count > 0 ? repeated.repeat_count : 0);
    if (remaining < count) return repeated;
    remaining -= count;
  }
  throw std::out_of_range(std::string(kind) + " dimension " + std::to_string(i) + " requested, but there are only " +
                          std::to_string(i - remaining));
}

template <typename T>
std::size_t CountDimensions(const std::vector<RepeatedRange<T>>& ranges) {
  std::size_t total = 0;
  for (const RepeatedRange<T>& repeated : ranges) {
    if (repeated.repeat_count > 0) total += static_cast<std::size_t>(repeated.repeat_count);
  }
  return total;
}

}  // namespace

std::size_t Space::NumIntDimensions() const { return CountDimensions(ints); }
std::size_t Space::NumDoubleDimensions() const { return CountDimensions(doubles); }
IntRange Space::IntDimension(std::size_t i) const { return FindDimension(ints, i, "int").range; }
DoubleRange Space::DoubleDimension(std::size_t i) const { return FindDimension(doubles, i, "double").range; }

// Case-sensitive, as the C parser (probe 4: "Episodic" is "other").
ProblemKind TaskSpec::problem_kind() const {
  if (problem_type == "episodic") return ProblemKind::kEpisodic;
  if (problem_type == "continuing") return ProblemKind::kContinuing;
  return ProblemKind::kOther;
}

std::string ParseError::Message() const {
  return "at byte " + std::to_string(byte) + ": expected " + expected + ", got " + found;
}

ParseResult Parse(std::string_view text) { return Parser(text).Run(); }

std::optional<std::string> Validate(const TaskSpec& spec) {
  if (spec.problem_type.empty()) return "the problem type is empty";
  for (char c : spec.problem_type) {
    if (IsSeparator(c)) return "the problem type " + Quote(spec.problem_type) + " contains whitespace";
  }
  if (!(spec.discount_factor >= 0 && spec.discount_factor <= 1)) {
    return "the discount factor " + std::to_string(spec.discount_factor) + " is outside [0, 1]";
  }
  if (auto problem = FindBadSpace("observations", spec.observations)) return problem;
  if (auto problem = FindBadSpace("actions", spec.actions)) return problem;
  if (auto problem = FindBadRange(spec.reward)) return "the reward range " + *problem;
  if (spec.extra) {
    // The parser skips all whitespace after EXTRA, so such text could not come back.
    if (spec.extra->empty()) return std::string("the extra text is empty (use nullopt for no extra)");
    if (IsSeparator(spec.extra->front())) return "the extra text starts with whitespace";
  }
  return std::nullopt;
}

std::string Emit(const TaskSpec& spec) {
  std::string out = "VERSION ";
  out += TaskSpec::kVersion;
  out += " PROBLEMTYPE ";
  out += spec.problem_type;
  out += " DISCOUNTFACTOR ";
  AppendReal(out, spec.discount_factor);
  out += " OBSERVATIONS ";
  AppendSpace(out, spec.observations);
  out += "ACTIONS ";
  AppendSpace(out, spec.actions);
  out += "REWARDS ";
  AppendRange(out, spec.reward);
  // Always EXTRA, even with no text: the C encoder drops it, and its output then no longer parses
  // (TASKSPEC.md "Encoder"; cases 6, 8, 25).
  out += " EXTRA";
  if (spec.extra) {
    out += ' ';
    out += *spec.extra;
  }
  return out;
}

}  // namespace rlbridge::taskspec
