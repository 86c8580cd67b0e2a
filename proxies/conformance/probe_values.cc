#include "proxies/conformance/probe_values.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <type_traits>

namespace rlbridge::conformance {

namespace {

using taskspec::Bound;

template <class T>
T PickInside(const taskspec::Range<T>& range, std::uint32_t step) {
  const bool low = range.min.is_value(), high = range.max.is_value();
  if constexpr (std::is_same_v<T, std::int32_t>) {
    if (low && high) {
      const std::int64_t width = std::int64_t{range.max.value()} - range.min.value() + 1;
      return static_cast<std::int32_t>(range.min.value() + static_cast<std::int64_t>(step) % width);
    }
    if (low) return range.min.value();
    if (high) return range.max.value();
    return static_cast<std::int32_t>(step % 5);
  } else {
    if (low && high) return range.min.value() + (range.max.value() - range.min.value()) * ((step % 5) / 4.0);
    if (low) return range.min.value();
    if (high) return range.max.value();
    return (step % 5) / 4.0;
  }
}

template <class T>
bool Inside(const taskspec::Range<T>& range, T value) {
  if constexpr (std::is_same_v<T, double>) {
    if (std::isnan(value)) return false;
  }
  if (range.min.is_value() && value < range.min.value()) return false;
  if (range.max.is_value() && value > range.max.value()) return false;
  return true;
}

template <class T>
std::string BoundText(const Bound<T>& bound) {
  switch (bound.kind()) {
    case Bound<T>::Kind::kNegInf: return "NEGINF";
    case Bound<T>::Kind::kPosInf: return "POSINF";
    case Bound<T>::Kind::kUnspec: return "UNSPEC";
    case Bound<T>::Kind::kValue: break;
  }
  if constexpr (std::is_same_v<T, double>) return DoubleText(bound.value());
  return std::to_string(bound.value());
}

template <class T>
std::string RangeText(const taskspec::Range<T>& range) {
  return "(" + BoundText(range.min) + " " + BoundText(range.max) + ")";
}

std::string Count(std::size_t n, const char* noun) { return std::to_string(n) + " " + noun + (n == 1 ? "" : "s"); }

}  // namespace

wire::AbstractType ValueInside(const taskspec::Space& space, std::uint32_t step) {
  wire::AbstractType value;
  for (std::size_t i = 0; i < space.NumIntDimensions(); ++i)
    value.ints.push_back(PickInside(space.IntDimension(i), step + static_cast<std::uint32_t>(i)));
  for (std::size_t i = 0; i < space.NumDoubleDimensions(); ++i)
    value.doubles.push_back(PickInside(space.DoubleDimension(i), step + static_cast<std::uint32_t>(i)));
  for (std::int32_t i = 0; i < space.char_count; ++i) value.chars.push_back(static_cast<char>('a' + (step + i) % 26));
  return value;
}

wire::AbstractType RandomInside(const taskspec::Space& space, std::mt19937& rng) {
  wire::AbstractType value;
  for (std::size_t i = 0; i < space.NumIntDimensions(); ++i) {
    const taskspec::IntRange range = space.IntDimension(i);
    if (range.min.is_value() && range.max.is_value())
      value.ints.push_back(std::uniform_int_distribution<std::int32_t>(range.min.value(), range.max.value())(rng));
    else
      value.ints.push_back(PickInside(range, 0));
  }
  for (std::size_t i = 0; i < space.NumDoubleDimensions(); ++i) {
    const taskspec::DoubleRange range = space.DoubleDimension(i);
    if (range.min.is_value() && range.max.is_value())
      value.doubles.push_back(std::uniform_real_distribution<double>(range.min.value(), range.max.value())(rng));
    else
      value.doubles.push_back(PickInside(range, 0));
  }
  for (std::int32_t i = 0; i < space.char_count; ++i)
    value.chars.push_back(static_cast<char>(std::uniform_int_distribution<int>('a', 'z')(rng)));
  return value;
}

std::optional<std::string> OutsideOf(const taskspec::Space& space, const wire::AbstractType& value) {
  if (value.ints.size() != space.NumIntDimensions() || value.doubles.size() != space.NumDoubleDimensions() ||
      value.chars.size() != static_cast<std::size_t>(space.char_count))
    return Summary(value) + " where the task spec declares " + Count(space.NumIntDimensions(), "int") + ", " +
           Count(space.NumDoubleDimensions(), "double") + " and " +
           Count(static_cast<std::size_t>(space.char_count), "char");
  for (std::size_t i = 0; i < value.ints.size(); ++i)
    if (!Inside(space.IntDimension(i), value.ints[i]))
      return "ints[" + std::to_string(i) + "] = " + std::to_string(value.ints[i]) + " outside " +
             RangeText(space.IntDimension(i));
  for (std::size_t i = 0; i < value.doubles.size(); ++i)
    if (!Inside(space.DoubleDimension(i), value.doubles[i]))
      return "doubles[" + std::to_string(i) + "] = " + DoubleText(value.doubles[i]) + " outside " +
             RangeText(space.DoubleDimension(i));
  return std::nullopt;
}

taskspec::Space Widened(taskspec::Space space) {
  for (auto& ints : space.ints)
    ints.range = {std::numeric_limits<std::int32_t>::min(), std::numeric_limits<std::int32_t>::max()};
  for (auto& doubles : space.doubles) doubles.range = {taskspec::DoubleBound::NegInf(), taskspec::DoubleBound::PosInf()};
  return space;
}

taskspec::Space LargeSpaceLike(const taskspec::Space& like) {
  const bool ints = like.NumIntDimensions() > 0, doubles = like.NumDoubleDimensions() > 0;
  const bool mixed = ints == doubles;  // both, or neither
  const taskspec::IntRange int_range = ints ? like.IntDimension(0) : taskspec::IntRange{-1000, 1000};
  const taskspec::DoubleRange double_range = doubles ? like.DoubleDimension(0) : taskspec::DoubleRange{-1.0, 1.0};
  taskspec::Space space;
  // 12 + 4 ni + 8 nd = 600,012 in each case.
  if (mixed || ints) space.ints.push_back({mixed ? 50'000 : 150'000, int_range});
  if (mixed || doubles) space.doubles.push_back({mixed ? 50'000 : 75'000, double_range});
  return space;
}

namespace {

std::int32_t Lowest(const taskspec::IntRange& range) {
  return range.min.is_value() ? range.min.value() : std::numeric_limits<std::int32_t>::min();
}
std::int32_t Highest(const taskspec::IntRange& range) {
  return range.max.is_value() ? range.max.value() : std::numeric_limits<std::int32_t>::max();
}
double Lowest(const taskspec::DoubleRange& range) {
  return range.min.is_value() ? range.min.value() : -std::numeric_limits<double>::max();
}
double Highest(const taskspec::DoubleRange& range) {
  return range.max.is_value() ? range.max.value() : std::numeric_limits<double>::max();
}

// -0.0 and the smallest denormal: the doubles an encoder that narrows or drops the sign gets wrong.
std::vector<double> SubtleDoubles() { return {-0.0, std::numeric_limits<double>::denorm_min()}; }

}  // namespace

std::vector<wire::AbstractType> ExtremeIntsInside(const taskspec::Space& space) {
  std::vector<wire::AbstractType> values(2, ValueInside(space, 0));
  for (std::size_t i = 0; i < space.NumIntDimensions(); ++i) {
    values[0].ints[i] = Lowest(space.IntDimension(i));
    values[1].ints[i] = Highest(space.IntDimension(i));
  }
  return values;
}

std::vector<wire::AbstractType> ExtremeDoublesInside(const taskspec::Space& space) {
  std::vector<wire::AbstractType> values(2, ValueInside(space, 0));
  for (std::size_t i = 0; i < space.NumDoubleDimensions(); ++i) {
    values[0].doubles[i] = Lowest(space.DoubleDimension(i));
    values[1].doubles[i] = Highest(space.DoubleDimension(i));
  }
  for (const double subtle : SubtleDoubles()) {
    wire::AbstractType value = ValueInside(space, 0);
    bool any = false;
    for (std::size_t i = 0; i < space.NumDoubleDimensions(); ++i)
      if (Inside(space.DoubleDimension(i), subtle)) value.doubles[i] = subtle, any = true;
    if (any) values.push_back(std::move(value));
  }
  return values;
}

std::vector<double> ExtremeRewardsInside(const taskspec::DoubleRange& rewards) {
  std::vector<double> values{Lowest(rewards), Highest(rewards)};
  for (const double subtle : SubtleDoubles())
    if (Inside(rewards, subtle)) values.push_back(subtle);
  return values;
}

std::vector<std::int32_t> ExtremeInts() {
  return {std::numeric_limits<std::int32_t>::min(), std::numeric_limits<std::int32_t>::max(), -1, 0};
}

std::vector<double> ExtremeDoubles() {
  using limits = std::numeric_limits<double>;
  return {0.0, -0.0, limits::denorm_min(), limits::max(), -limits::max(), limits::infinity(), -limits::infinity(),
          limits::quiet_NaN()};
}

std::string DoubleText(double value) {
  if (std::isnan(value)) return "nan";
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", value);
  return text;
}

std::string LongAsciiMessage() {
  std::string text;
  text.reserve(100 * 1024);
  for (std::size_t i = 0; text.size() < 100 * 1024; ++i) text += "block " + std::to_string(i) + ";";
  text.resize(100 * 1024);
  return text;
}

bool IsAscii(std::string_view text) {
  for (const char c : text)
    if (static_cast<unsigned char>(c) >= 0x80) return false;
  return true;
}

bool IsValidUtf8(std::string_view text) {
  for (std::size_t i = 0; i < text.size();) {
    const auto lead = static_cast<unsigned char>(text[i]);
    const std::size_t length = lead < 0x80 ? 1 : (lead >> 5) == 0x6 ? 2 : (lead >> 4) == 0xE ? 3 : (lead >> 3) == 0x1E ? 4 : 0;
    if (length == 0 || i + length > text.size()) return false;
    for (std::size_t k = 1; k < length; ++k)
      if ((static_cast<unsigned char>(text[i + k]) >> 6) != 0x2) return false;
    i += length;
  }
  return true;
}

std::string Summary(const wire::AbstractType& value) {
  auto list = [](const auto& values, auto text) {
    std::string out = " [";
    for (std::size_t i = 0; i < values.size() && i < 4; ++i) out += (i ? ", " : "") + text(values[i]);
    return out + (values.size() > 4 ? ", ...]" : "]");
  };
  std::string out;
  auto add = [&out](const std::string& part) { out += (out.empty() ? "" : ", ") + part; };
  if (!value.ints.empty())
    add(Count(value.ints.size(), "int") + list(value.ints, [](std::int32_t v) { return std::to_string(v); }));
  if (!value.doubles.empty()) add(Count(value.doubles.size(), "double") + list(value.doubles, DoubleText));
  if (!value.chars.empty()) add(Count(value.chars.size(), "char") + " " + QuoteText(value.chars, 8));
  return out.empty() ? "an empty abstract type (0/0/0)" : out;
}

std::string QuoteText(std::string_view text, std::size_t shown) {
  if (text.size() <= shown) return "'" + std::string(text) + "'";
  return "'" + std::string(text.substr(0, shown)) + "...' (" + std::to_string(text.size()) + " bytes)";
}

}  // namespace rlbridge::conformance
