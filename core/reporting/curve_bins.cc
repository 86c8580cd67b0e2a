#include "core/reporting/curve_bins.h"

#include <algorithm>

namespace rlbridge {

CurveBins::CurveBins(std::size_t max_bins, std::int64_t points_per_bin)
    : bins_(std::max<std::size_t>(2, max_bins + max_bins % 2)), points_per_bin_(std::max<std::int64_t>(1, points_per_bin)) {}

void CurveBins::Add(double x, double y) {
  auto index = static_cast<std::size_t>(points_ / points_per_bin_);
  if (index >= bins_.size()) {
    MergePairs();
    index = static_cast<std::size_t>(points_ / points_per_bin_);
  }
  ++points_;
  if (index == used_) {
    bins_[used_++] = CurveBin{.count = 1, .first_x = x, .last_x = x, .sum_x = x, .sum_y = y, .min_y = y, .max_y = y};
    return;
  }
  CurveBin& bin = bins_[index];
  ++bin.count;
  bin.last_x = x;
  bin.sum_x += x;
  bin.sum_y += y;
  bin.min_y = std::min(bin.min_y, y);
  bin.max_y = std::max(bin.max_y, y);
}

// Only called with every bin full (used_ == max_bins, an even number), so each pair is two whole
// bins and the merged ones are whole too.
void CurveBins::MergePairs() {
  for (std::size_t j = 0; j < used_ / 2; ++j) {
    const CurveBin& a = bins_[2 * j];
    const CurveBin& b = bins_[2 * j + 1];
    bins_[j] = CurveBin{.count = a.count + b.count,
                        .first_x = a.first_x,
                        .last_x = b.last_x,
                        .sum_x = a.sum_x + b.sum_x,
                        .sum_y = a.sum_y + b.sum_y,
                        .min_y = std::min(a.min_y, b.min_y),
                        .max_y = std::max(a.max_y, b.max_y)};
  }
  used_ /= 2;
  points_per_bin_ *= 2;
}

}  // namespace rlbridge
