// How the tabular agents (Q-learning, SARSA, tabular actor-critic) lay out their tables over finite
// int spaces (COMPONENTS.md §5: one row per state, max − min + 1 values per dimension).
//
// A state of several dimensions is one row index by mixed radix over the described ranges, the
// first dimension most significant: index = (…((x_0 − min_0)·n_1 + (x_1 − min_1))·n_2 + …), with
// n_i = max_i − min_i + 1 counted in 64 bits, so a full int32 range is 2^32 values, not an overflow.
// A table larger than kMaxTableCells is refused when the experiment starts, with the sizes in the
// message, rather than failing to allocate or mis-indexing later.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "core/types.h"

namespace rlbridge {

// 2^26 cells: 512 MiB of doubles, the most a tabular agent will allocate.
inline constexpr std::int64_t kMaxTableCells = std::int64_t{1} << 26;

// Throws std::runtime_error naming `who` unless there is at least one state dimension and exactly
// one action dimension (the tabular agents pick one action index).
void RequireTabularDimensions(const SpaceDescription<int>& state, const SpaceDescription<int>& action,
                              const std::string& who);

// max − min + 1 of a described int dimension, in 64 bits; throws std::runtime_error naming `who`
// when a bound is missing or max < min.
std::int64_t ValueCount(const SpaceDescription<int>& space, std::size_t dimension, const std::string& who);

class StateIndexer {
 public:
  // Reads every dimension's range; throws std::runtime_error naming `who` if a bound is missing, a
  // range is empty, there are no dimensions, or states × cells_per_state exceeds kMaxTableCells.
  void Describe(const SpaceDescription<int>& space, std::int64_t cells_per_state, const std::string& who);
  std::int64_t StateCount() const { return state_count_; }
  // Throws std::runtime_error naming the dimension and its range when the state is outside them.
  std::int64_t Index(const State<int>& state) const;

 private:
  [[noreturn]] void ThrowOutside(const State<int>& state) const;

  std::string who_;
  std::vector<int> min_, max_;
  std::vector<std::int64_t> count_;
  std::int64_t state_count_ = 0;
};

// A one-dimensional int action space as indices 0 … count − 1.
struct DiscreteActions {
  int min = 0;
  int count = 0;
  // Throws std::runtime_error naming `who` unless the space has one dimension of at most
  // kMaxTableCells values.
  static DiscreteActions Describe(const SpaceDescription<int>& space, const std::string& who);
  // Throws std::runtime_error when the action is outside min … min + count − 1.
  int Index(const Action<int>& action, const std::string& who) const;
  int Value(int index) const { return static_cast<int>(static_cast<std::int64_t>(min) + index); }
};

// Row by row, then the row sums: the order dotRL's golden traces summed a table in.
double SumByRows(std::span<const double> table, std::int64_t row_length);

}  // namespace rlbridge
