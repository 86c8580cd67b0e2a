// NumPy's default generator, reproduced: np.random.Generator(np.random.PCG64(np.random.SeedSequence(s))),
// the one Gymnasium's reset(seed=s) makes (gymnasium/utils/seeding.py). With it an environment
// starts an episode where Gymnasium's would from the same seed, bit for bit.
//
// Sources, read in NumPy 2.4 (numpy/random/bit_generator.pyx, _pcg64.pyx, src/pcg64/pcg64.h,
// src/distributions/distributions.c) and checked against NumPy live by
// tests/environments/classic_control_oracle_test.py:
// * SeedSequence: the seed's 32-bit words (little end first; 0 is one word) are hashed into a pool of
//   4 words (mix_entropy), and generate_state hashes the pool cyclically into the words asked for.
// * PCG64: a 128-bit LCG (multiplier 0x2360ED051FC65DA44385DF649FCCF645) seeded with
//   generate_state(4, uint64) = (state high, state low, increment high, increment low), as
//   pcg_setseq_128_srandom_r does; each draw steps, then outputs XSL-RR of the new state.
// * random_standard_uniform: (next_uint64 >> 11) * 2^-53; uniform(low, high) = low + (high - low) * u.
// This is a tool beside the platform's own seeding (core/rng.h), which it leaves unchanged.
#pragma once

#include <array>
#include <cstdint>

namespace rlbridge::numpy_random {

// np.random.SeedSequence(seed).generate_state(N, np.uint32), for a seed below 2^64 and no spawn key.
template <std::size_t N>
std::array<std::uint32_t, N> SeedSequenceState(std::uint64_t seed) {
  constexpr std::uint32_t kInitA = 0x43b0d7e5, kMultA = 0x931e8875, kInitB = 0x8b51f9dd, kMultB = 0x58f38ded;
  constexpr std::uint32_t kMixMultL = 0xca01f9dd, kMixMultR = 0x4973f715;
  constexpr int kXShift = 16;
  constexpr std::size_t kPoolSize = 4;
  std::uint32_t hash_const = kInitA;
  auto hashmix = [&hash_const](std::uint32_t value) {
    value ^= hash_const;
    hash_const *= kMultA;
    value *= hash_const;
    return value ^ (value >> kXShift);
  };
  auto mix = [](std::uint32_t x, std::uint32_t y) {
    std::uint32_t result = kMixMultL * x - kMixMultR * y;
    return result ^ (result >> kXShift);
  };
  // The seed as 32-bit words, least significant first; at most 2 words, so all fit in the pool.
  std::array<std::uint32_t, 2> entropy{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32)};
  const std::size_t entropy_words = (seed >> 32) != 0 ? 2 : 1;
  std::array<std::uint32_t, kPoolSize> pool{};
  for (std::size_t i = 0; i < kPoolSize; ++i) pool[i] = hashmix(i < entropy_words ? entropy[i] : 0);
  for (std::size_t src = 0; src < kPoolSize; ++src)
    for (std::size_t dst = 0; dst < kPoolSize; ++dst)
      if (src != dst) pool[dst] = mix(pool[dst], hashmix(pool[src]));

  std::array<std::uint32_t, N> state{};
  hash_const = kInitB;
  for (std::size_t i = 0; i < N; ++i) {
    std::uint32_t value = pool[i % kPoolSize] ^ hash_const;
    hash_const *= kMultB;
    value *= hash_const;
    state[i] = value ^ (value >> kXShift);
  }
  return state;
}

// np.random.PCG64(np.random.SeedSequence(seed)) with Generator's uniform draws. Copyable, no heap.
class Pcg64 {
 public:
  explicit Pcg64(std::uint64_t seed) {
    // generate_state(4, np.uint64) is the 8 uint32 words read as little-endian pairs.
    const auto words = SeedSequenceState<8>(seed);
    std::array<std::uint64_t, 4> v{};
    for (std::size_t i = 0; i < 4; ++i) v[i] = words[2 * i] | (std::uint64_t{words[2 * i + 1]} << 32);
    const Uint128 initial_state = Make(v[0], v[1]), sequence = Make(v[2], v[3]);
    increment_ = (sequence << 1) | 1;
    state_ = 0;
    Step();
    state_ += initial_state;
    Step();
  }

  std::uint64_t NextUint64() {
    Step();
    const auto high = static_cast<std::uint64_t>(state_ >> 64), low = static_cast<std::uint64_t>(state_);
    const unsigned rotation = static_cast<unsigned>(high >> 58);
    const std::uint64_t folded = high ^ low;
    return (folded >> rotation) | (folded << ((64 - rotation) & 63));
  }
  // Generator.random(): uniform in [0, 1) with 53 random bits.
  double NextDouble() { return static_cast<double>(NextUint64() >> 11) * (1.0 / 9007199254740992.0); }
  // Generator.uniform(low, high) for one value (or one element of an array draw, in order).
  double Uniform(double low, double high) { return low + (high - low) * NextDouble(); }

  // The 128-bit state and increment, as PCG64().state reports them (for the tests).
  std::uint64_t StateHigh() const { return static_cast<std::uint64_t>(state_ >> 64); }
  std::uint64_t StateLow() const { return static_cast<std::uint64_t>(state_); }
  std::uint64_t IncrementHigh() const { return static_cast<std::uint64_t>(increment_ >> 64); }
  std::uint64_t IncrementLow() const { return static_cast<std::uint64_t>(increment_); }

 private:
  __extension__ using Uint128 = unsigned __int128;  // GCC and Clang; __extension__ keeps -Wpedantic quiet
  static constexpr Uint128 Make(std::uint64_t high, std::uint64_t low) { return (Uint128{high} << 64) | low; }
  void Step() { state_ = state_ * Make(0x2360ED051FC65DA4ULL, 0x4385DF649FCCF645ULL) + increment_; }

  Uint128 state_ = 0, increment_ = 0;
};

}  // namespace rlbridge::numpy_random
