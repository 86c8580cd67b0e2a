// The scripted sequence the golden traces were made with (COMPONENTS.md §7.4): the k-th draw,
// k = 1, 2, ..., is u_k = fmod(k * 0.6180339887498949, 1); NextInt(n) = floor(u_k * n).
#pragma once

#include <cmath>
#include <memory>
#include <string_view>

#include "core/rng.h"

namespace rlbridge::testing {

class GoldenRatioRng final : public Rng {
 public:
  double NextDouble() override {
    ++k_;
    return std::fmod(static_cast<double>(k_) * 0.6180339887498949, 1.0);
  }

 private:
  long long k_ = 0;
};

// Every stream starts its own sequence at k = 1, as each replaced System.Random did.
inline RngFactory GoldenRatioRngFactory() {
  return [](std::string_view) -> std::unique_ptr<Rng> { return std::make_unique<GoldenRatioRng>(); };
}

}  // namespace rlbridge::testing
