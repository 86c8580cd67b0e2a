// Mean and 99th percentile of the step latencies of one session, for its end-of-session line.
#pragma once

#include <cstddef>
#include <span>

namespace rlbridge::net {

struct LatencySummary {
  std::size_t count = 0;
  double mean_us = 0;
  double p99_us = 0;  // nearest rank: the smallest sample >= 99% of all samples
};

LatencySummary SummarizeLatencies(std::span<const float> samples_us);

}  // namespace rlbridge::net
