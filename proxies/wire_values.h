// Native state and action values <-> RL-Glue abstract types, for the proxies: an int value travels
// as the type's ints, a double value as its doubles (PROTOCOL.md §3), and what arrives is checked
// against the dimensionality the description promised before it is copied.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <type_traits>

#include "codec/wire/types.h"
#include "core/types.h"

namespace rlbridge::proxies {

// A view of native values, without copying (int is int32 on every platform rlbridge builds for).
template <class T>
wire::AbstractTypeView ViewOfValues(std::span<const T> values) {
  static_assert(std::is_same_v<int, std::int32_t>, "ints go to the wire as they are");
  if constexpr (std::is_same_v<T, int>) {
    return {values, {}, {}};
  } else {
    return {{}, values, {}};
  }
}

// "2 ints, 0 doubles and 1 char": what an abstract type holds, for error messages.
inline std::string DescribeContents(const wire::AbstractType& value) {
  auto count = [](std::size_t n, const char* one) {
    return std::to_string(n) + " " + one + (n == 1 ? "" : "s");
  };
  return count(value.ints.size(), "int") + ", " + count(value.doubles.size(), "double") + " and " +
         count(value.chars.size(), "char");
}

// "1 int" / "3 doubles": what a native value of `dimensionality` T needs.
template <class T>
std::string DescribeNeed(std::size_t dimensionality) {
  const char* name = std::is_same_v<T, int> ? "int" : "double";
  return std::to_string(dimensionality) + " " + name + (dimensionality == 1 ? "" : "s");
}

// Copies `from` into `into` when it holds exactly `dimensionality` values of T's wire type and none
// of the other number type; chars are accepted (and left out) only when `chars_allowed`. Returns
// false, leaving `into` unchanged, otherwise. Reuses `into`'s storage.
template <class T>
bool CopyValues(const wire::AbstractType& from, std::size_t dimensionality, bool chars_allowed, ValueVector<T>& into) {
  const bool ints = std::is_same_v<T, int>;
  const std::size_t own = ints ? from.ints.size() : from.doubles.size();
  const std::size_t other = ints ? from.doubles.size() : from.ints.size();
  if (own != dimensionality || other != 0 || (!chars_allowed && !from.chars.empty())) return false;
  into.Resize(dimensionality);
  if constexpr (std::is_same_v<T, int>) {
    std::copy(from.ints.begin(), from.ints.end(), into.Values().begin());
  } else {
    std::copy(from.doubles.begin(), from.doubles.end(), into.Values().begin());
  }
  return true;
}

// An observation into a native state: as CopyValues, except that a double state also takes the
// ints, first and converted, as a task spec with mixed observations describes it
// (description_taskspec.h); chars are left out.
template <class T>
bool CopyObservation(const wire::AbstractType& from, std::size_t dimensionality, ValueVector<T>& into) {
  if constexpr (std::is_same_v<T, int>) {
    return CopyValues<int>(from, dimensionality, /*chars_allowed=*/true, into);
  } else {
    if (from.ints.size() + from.doubles.size() != dimensionality) return false;
    into.Resize(dimensionality);
    const auto after_ints = std::copy(from.ints.begin(), from.ints.end(), into.Values().begin());
    std::copy(from.doubles.begin(), from.doubles.end(), after_ints);
    return true;
  }
}

}  // namespace rlbridge::proxies
