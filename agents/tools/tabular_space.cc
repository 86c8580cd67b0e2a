#include "agents/tools/tabular_space.h"

#include <stdexcept>

namespace rlbridge {

void RequireTabularDimensions(const SpaceDescription<int>& state, const SpaceDescription<int>& action,
                              const std::string& who) {
  if (state.Dimensionality() == 0 || action.Dimensionality() != 1)
    throw std::runtime_error(who + " needs at least one state and one action dimension (exactly one action dimension); "
                                   "the environment has " + std::to_string(state.Dimensionality()) + " and " +
                             std::to_string(action.Dimensionality()));
}

std::int64_t ValueCount(const SpaceDescription<int>& space, std::size_t dimension, const std::string& who) {
  const std::int64_t min = space.Min(dimension, who), max = space.Max(dimension, who);
  if (max < min)
    throw std::runtime_error(who + ": dimension " + std::to_string(dimension) + " is described as [" +
                             std::to_string(min) + ", " + std::to_string(max) + "], which holds no value");
  return max - min + 1;
}

void StateIndexer::Describe(const SpaceDescription<int>& space, std::int64_t cells_per_state, const std::string& who) {
  if (space.Dimensionality() == 0) throw std::runtime_error(who + " needs at least one state dimension; the environment has none");
  who_ = who;
  min_.clear();
  max_.clear();
  count_.clear();
  std::int64_t states = 1;
  std::string ranges;
  for (std::size_t i = 0; i < space.Dimensionality(); ++i) {
    const std::int64_t count = ValueCount(space, i, who);
    min_.push_back(space.Min(i, who));
    max_.push_back(space.Max(i, who));
    count_.push_back(count);
    ranges += (ranges.empty() ? "" : " x ") + std::to_string(count);
    // Checked before multiplying, so the product never overflows.
    if (count > kMaxTableCells / cells_per_state || states > kMaxTableCells / cells_per_state / count)
      throw std::runtime_error(who + ": a table over the described states (" + ranges +
                               (i + 1 < space.Dimensionality() ? " x ..." : "") + " values) with " +
                               std::to_string(cells_per_state) + " cells per state exceeds the limit of " +
                               std::to_string(kMaxTableCells) +
                               " cells (2^26); describe smaller state ranges or use an agent for continuous states");
    states *= count;
  }
  state_count_ = states;
}

std::int64_t StateIndexer::Index(const State<int>& state) const {
  if (state.Dimensionality() != count_.size()) ThrowOutside(state);
  std::int64_t index = 0;
  for (std::size_t i = 0; i < count_.size(); ++i) {
    const int x = state[i];
    if (x < min_[i] || x > max_[i]) ThrowOutside(state);
    index = index * count_[i] + (static_cast<std::int64_t>(x) - min_[i]);
  }
  return index;
}

void StateIndexer::ThrowOutside(const State<int>& state) const {
  if (state.Dimensionality() != count_.size())
    throw std::runtime_error(who_ + ": a state with " + std::to_string(state.Dimensionality()) +
                             " dimensions, the environment described " + std::to_string(count_.size()));
  for (std::size_t i = 0; i < count_.size(); ++i)
    if (state[i] < min_[i] || state[i] > max_[i])
      throw std::runtime_error(who_ + ": state dimension " + std::to_string(i) + " is " + std::to_string(state[i]) +
                               ", outside the described range [" + std::to_string(min_[i]) + ", " +
                               std::to_string(max_[i]) + "]");
  throw std::logic_error("StateIndexer::ThrowOutside on a state inside the ranges");
}

DiscreteActions DiscreteActions::Describe(const SpaceDescription<int>& space, const std::string& who) {
  if (space.Dimensionality() != 1)
    throw std::runtime_error(who + " needs one action dimension; the environment has " +
                             std::to_string(space.Dimensionality()));
  const std::int64_t count = ValueCount(space, 0, who);
  if (count > kMaxTableCells)
    throw std::runtime_error(who + ": " + std::to_string(count) + " actions exceed the table limit of " +
                             std::to_string(kMaxTableCells) + " cells (2^26); describe a smaller action range");
  return {space.Min(0, who), static_cast<int>(count)};
}

int DiscreteActions::Index(const Action<int>& action, const std::string& who) const {
  const std::int64_t index = static_cast<std::int64_t>(action.SingleValue()) - min;
  if (index < 0 || index >= count)
    throw std::runtime_error(who + ": action " + std::to_string(action.SingleValue()) +
                             " is outside the described range [" + std::to_string(min) + ", " +
                             std::to_string(static_cast<std::int64_t>(min) + count - 1) + "]");
  return static_cast<int>(index);
}

double SumByRows(std::span<const double> table, std::int64_t row_length) {
  double total = 0;
  for (std::size_t start = 0; start < table.size(); start += static_cast<std::size_t>(row_length)) {
    double row = 0;
    for (std::int64_t a = 0; a < row_length; ++a) row += table[start + static_cast<std::size_t>(a)];
    total += row;
  }
  return total;
}

}  // namespace rlbridge
