// The data RL-Glue carries: the abstract type (observation / action) and its wire size.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace rlbridge::wire {

// rl_abstract_type_t: counts first, then ints, doubles and chars in that fixed order
// (PROTOCOL.md §3). chars are raw bytes: neither NUL-terminated nor text.
struct AbstractType {
  std::vector<std::int32_t> ints;
  std::vector<double> doubles;
  std::string chars;

  // Bytes on the wire: 12 + 4 ni + 8 nd + nc.
  std::size_t WireSize() const { return 12 + 4 * ints.size() + 8 * doubles.size() + chars.size(); }
  bool operator==(const AbstractType&) const = default;
};

// A non-owning view, so native components can be encoded without first copying into vectors.
struct AbstractTypeView {
  std::span<const std::int32_t> ints;
  std::span<const double> doubles;
  std::string_view chars;

  AbstractTypeView() = default;
  AbstractTypeView(std::span<const std::int32_t> i, std::span<const double> d, std::string_view c)
      : ints(i), doubles(d), chars(c) {}
  AbstractTypeView(const AbstractType& a)  // NOLINT(google-explicit-constructor): a view of it
      : ints(a.ints), doubles(a.doubles), chars(a.chars) {}
  std::size_t WireSize() const { return 12 + 4 * ints.size() + 8 * doubles.size() + chars.size(); }
};

}  // namespace rlbridge::wire
