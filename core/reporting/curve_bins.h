// A learning curve held in bounded memory with no point skipped: consecutive points (x, y) go
// into bins of k points each, and a bin keeps the count, the sums of x and y, and y's min and max.
// When a new point would need bin number max_bins, neighbouring bins merge in pairs (0+1, 2+3,
// ...) and k doubles; so with k0 the starting width, bin j always holds points j*k .. j*k+k-1
// (counted from 0 in the order added), k = k0 * 2^m is the smallest such width giving at most
// max_bins bins, and the last bin may be partial. `rlbridge ui` bins every episode of a running
// experiment this way (the live curve and the Plot link), `rlbridge plot --max-points` a CSV's rows.
//
//   CurveBins bins(512);
//   bins.Add(episode, episode_return);      // no allocation: the bins are allocated here, once
//   for (const CurveBin& bin : bins.bins()) draw(bin.mean_x(), bin.mean_y(), bin.min_y, bin.max_y);
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace rlbridge {

struct CurveBin {
  std::int64_t count = 0;
  double first_x = 0, last_x = 0;
  double sum_x = 0, sum_y = 0;
  double min_y = 0, max_y = 0;
  double mean_x() const { return sum_x / static_cast<double>(count); }
  double mean_y() const { return sum_y / static_cast<double>(count); }
};

class CurveBins {
 public:
  // max_bins is rounded up to an even number of at least 2 (pairs merge); points_per_bin >= 1 is
  // the starting width (a fixed width when max_bins is never reached).
  explicit CurveBins(std::size_t max_bins, std::int64_t points_per_bin = 1);

  void Add(double x, double y);

  std::span<const CurveBin> bins() const { return {bins_.data(), used_}; }
  std::int64_t points_per_bin() const { return points_per_bin_; }
  std::int64_t points() const { return points_; }  // ever added
  std::size_t max_bins() const { return bins_.size(); }

 private:
  void MergePairs();

  std::vector<CurveBin> bins_;
  std::size_t used_ = 0;
  std::int64_t points_per_bin_;
  std::int64_t points_ = 0;
};

}  // namespace rlbridge
