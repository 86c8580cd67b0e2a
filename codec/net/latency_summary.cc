#include "codec/net/latency_summary.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <numeric>
#include <vector>

namespace rlbridge::net {
namespace {

// The nearest rank of the 99th percentile among `count` samples, 1-based.
std::uint64_t P99Rank(std::uint64_t count) {
  const auto rank = static_cast<std::uint64_t>(std::ceil(0.99 * static_cast<double>(count)));
  return std::max<std::uint64_t>(rank, 1);
}

}  // namespace

std::size_t LatencyHistogram::BucketOf(std::uint64_t ns) {
  if (ns < kSubBuckets) return static_cast<std::size_t>(ns);
  const int exponent = std::bit_width(ns) - 1;  // >= 4
  const int shift = exponent - 4;
  const auto sub = static_cast<std::size_t>((ns >> shift) & (kSubBuckets - 1));
  return kSubBuckets + static_cast<std::size_t>(shift) * kSubBuckets + sub;
}

std::uint64_t LatencyHistogram::LowerEdge(std::size_t bucket) {
  if (bucket < kSubBuckets) return bucket;
  const std::size_t shift = (bucket - kSubBuckets) / kSubBuckets;
  const std::uint64_t sub = (bucket - kSubBuckets) % kSubBuckets;
  return (kSubBuckets + sub) << shift;
}

std::uint64_t LatencyHistogram::UpperEdge(std::size_t bucket) {
  if (bucket < kSubBuckets) return bucket + 1;
  const std::size_t shift = (bucket - kSubBuckets) / kSubBuckets;
  const std::uint64_t sub = (bucket - kSubBuckets) % kSubBuckets;
  return (kSubBuckets + sub + 1) << shift;  // the top bucket's edge wraps to 0: capped by max_ns_
}

void LatencyHistogram::Add(std::chrono::nanoseconds latency) {
  const auto ns = static_cast<std::uint64_t>(std::max<std::int64_t>(latency.count(), 0));
  ++counts_[BucketOf(ns)];
  ++count_;
  max_ns_ = std::max(max_ns_, ns);
  sum_ns_ += static_cast<long double>(ns);
}

LatencySummary LatencyHistogram::Summary() const {
  LatencySummary summary;
  summary.count = count_;
  if (count_ == 0) return summary;
  summary.mean_us = static_cast<double>(sum_ns_ / static_cast<long double>(count_)) / 1000.0;
  const std::uint64_t rank = P99Rank(count_);
  std::uint64_t seen = 0;
  for (std::size_t bucket = 0; bucket < kBuckets; ++bucket) {
    seen += counts_[bucket];
    if (seen < rank) continue;
    // Integer buckets below 16 ns hold one value each: their lower edge is exact.
    const std::uint64_t edge = bucket < kSubBuckets ? LowerEdge(bucket) : UpperEdge(bucket);
    const std::uint64_t p99 = edge == 0 ? max_ns_ : std::min(edge, max_ns_);
    summary.p99_us = static_cast<double>(p99) / 1000.0;
    break;
  }
  return summary;
}

LatencySummary SummarizeLatencies(std::span<const float> samples_us) {
  LatencySummary summary;
  summary.count = samples_us.size();
  if (samples_us.empty()) return summary;
  summary.mean_us = std::accumulate(samples_us.begin(), samples_us.end(), 0.0) / static_cast<double>(samples_us.size());
  std::vector<float> sorted(samples_us.begin(), samples_us.end());
  const auto index = static_cast<std::size_t>(P99Rank(sorted.size()) - 1);
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(index), sorted.end());
  summary.p99_us = sorted[index];
  return summary;
}

}  // namespace rlbridge::net
