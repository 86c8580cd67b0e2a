// Mean and 99th percentile of the step latencies of one session, for its end-of-session line,
// in fixed memory however long the session runs.
#pragma once

#include <array>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <span>

namespace rlbridge::net {

struct LatencySummary {
  std::size_t count = 0;
  double mean_us = 0;
  double p99_us = 0;  // nearest rank: the smallest sample >= 99% of all samples
};

// A log-bucket histogram of durations in whole nanoseconds: exact below 16 ns, then 16 buckets
// per power of two. Resolution of p99: the reported value is the upper edge of the bucket that
// holds the exact nearest-rank p99 (capped at the largest sample), so
//   exact p99 <= reported p99 < exact p99 * (1 + 1/16), i.e. at most 6.25% high, never low
// (plus the sub-nanosecond rounding of the input). The mean is exact (a running sum).
// 976 counters (7.8 KB) cover every 64-bit duration; Add neither allocates nor branches on size.
class LatencyHistogram {
 public:
  static constexpr int kSubBuckets = 16;
  static constexpr std::size_t kBuckets = kSubBuckets + (64 - 4) * kSubBuckets;

  void Add(std::chrono::nanoseconds latency);
  LatencySummary Summary() const;

  // The bucket a duration falls in, and the durations [lower, upper) that bucket holds.
  static std::size_t BucketOf(std::uint64_t nanoseconds);
  static std::uint64_t LowerEdge(std::size_t bucket);
  static std::uint64_t UpperEdge(std::size_t bucket);

 private:
  std::array<std::uint64_t, kBuckets> counts_{};
  std::uint64_t count_ = 0;
  std::uint64_t max_ns_ = 0;
  long double sum_ns_ = 0;
};

// The exact figures of a list of samples (sorts a copy): the reference the histogram is tested
// against.
LatencySummary SummarizeLatencies(std::span<const float> samples_us);

}  // namespace rlbridge::net
