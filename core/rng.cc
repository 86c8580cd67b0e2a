#include "core/rng.h"

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace rlbridge {

int Rng::NextInt(int n) {
  if (n <= 0) throw std::invalid_argument("NextInt(" + std::to_string(n) + "): the range must be positive");
  int value = static_cast<int>(std::floor(NextDouble() * n));
  // u < 1 cannot round up to n for any int n, but a scripted Rng might return 1 - tiny; stay in range.
  return value < n ? value : n - 1;
}

namespace {
// The seed words: the master seed's two halves, then the stream name's bytes. seed_seq mixes them,
// so streams "agent" and "environment" of one seed are unrelated.
std::seed_seq SeedSequence(std::uint64_t master_seed, std::string_view stream_name) {
  std::vector<std::uint32_t> words{static_cast<std::uint32_t>(master_seed), static_cast<std::uint32_t>(master_seed >> 32)};
  for (unsigned char c : stream_name) words.push_back(c);
  return std::seed_seq(words.begin(), words.end());
}
}  // namespace

SeededRng::SeededRng(std::uint64_t master_seed, std::string_view stream_name) {
  std::seed_seq seeds = SeedSequence(master_seed, stream_name);
  engine_.seed(seeds);
}

double SeededRng::NextDouble() {
  // The top 53 bits as a fraction: exactly representable, uniform on the 2^53 grid of [0, 1).
  return static_cast<double>(engine_() >> 11) * 0x1.0p-53;
}

RngFactory SeededRngFactory(std::uint64_t master_seed) {
  return [master_seed](std::string_view stream_name) -> std::unique_ptr<Rng> {
    return std::make_unique<SeededRng>(master_seed, stream_name);
  };
}

}  // namespace rlbridge
