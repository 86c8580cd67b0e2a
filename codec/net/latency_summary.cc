#include "codec/net/latency_summary.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

namespace rlbridge::net {

LatencySummary SummarizeLatencies(std::span<const float> samples_us) {
  LatencySummary summary;
  summary.count = samples_us.size();
  if (samples_us.empty()) return summary;
  summary.mean_us = std::accumulate(samples_us.begin(), samples_us.end(), 0.0) / static_cast<double>(samples_us.size());
  std::vector<float> sorted(samples_us.begin(), samples_us.end());
  const auto rank = static_cast<std::size_t>(std::ceil(0.99 * static_cast<double>(sorted.size())));
  const auto index = std::max<std::size_t>(rank, 1) - 1;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(index), sorted.end());
  summary.p99_us = sorted[index];
  return summary;
}

}  // namespace rlbridge::net
