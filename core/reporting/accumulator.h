// What a report column shows of its value (COMPONENTS.md §2.8 accumulators, trimmed to what a
// results table needs): the value at the moment of the row, or a statistic over the samples taken
// since the previous row. Absent samples (std::nullopt) are skipped, as dotRL skips null.
#pragma once

#include <optional>
#include <span>
#include <string_view>

namespace rlbridge {

enum class Accumulator { kCurrent, kMean, kSum, kMin, kMax, kCount };

// The spellings a report spec accepts, in the order `rlbridge run --help` lists them.
std::span<const std::string_view> AccumulatorNames();
std::optional<Accumulator> ParseAccumulator(std::string_view name);
std::string_view AccumulatorName(Accumulator accumulator);

// The running statistics of one column's window, reset after each row. An empty window has
// sum 0 and count 0, and no mean, minimum or maximum.
class SampleWindow {
 public:
  void Add(std::optional<double> sample);
  void Reset() { *this = SampleWindow{}; }

  // The statistic `accumulator` names; kCurrent is not a window statistic (the column reads it).
  std::optional<double> Statistic(Accumulator accumulator) const;

 private:
  double sum_ = 0;
  double min_ = 0;
  double max_ = 0;
  long long count_ = 0;
};

}  // namespace rlbridge
