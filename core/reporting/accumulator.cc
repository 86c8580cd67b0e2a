#include "core/reporting/accumulator.h"

#include <algorithm>
#include <array>

namespace rlbridge {
namespace {
// Indexed by the enumerator's value.
constexpr std::array<std::string_view, 6> kAccumulatorNames{"current", "mean", "sum", "min", "max", "count"};
}  // namespace

std::span<const std::string_view> AccumulatorNames() { return kAccumulatorNames; }

std::optional<Accumulator> ParseAccumulator(std::string_view name) {
  for (std::size_t i = 0; i < kAccumulatorNames.size(); ++i)
    if (kAccumulatorNames[i] == name) return static_cast<Accumulator>(i);
  return std::nullopt;
}

std::string_view AccumulatorName(Accumulator accumulator) {
  return kAccumulatorNames[static_cast<std::size_t>(accumulator)];
}

void SampleWindow::Add(std::optional<double> sample) {
  if (!sample) return;
  min_ = count_ == 0 ? *sample : std::min(min_, *sample);
  max_ = count_ == 0 ? *sample : std::max(max_, *sample);
  sum_ += *sample;
  ++count_;
}

std::optional<double> SampleWindow::Statistic(Accumulator accumulator) const {
  switch (accumulator) {
    case Accumulator::kSum: return sum_;
    case Accumulator::kCount: return static_cast<double>(count_);
    case Accumulator::kMean: return count_ == 0 ? std::nullopt : std::optional(sum_ / static_cast<double>(count_));
    case Accumulator::kMin: return count_ == 0 ? std::nullopt : std::optional(min_);
    case Accumulator::kMax: return count_ == 0 ? std::nullopt : std::optional(max_);
    case Accumulator::kCurrent: break;
  }
  return std::nullopt;
}

}  // namespace rlbridge
