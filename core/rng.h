// Randomness. A component draws only from the stream the experiment binds to it, so one master seed
// reproduces a run bit for bit and tests can inject a scripted sequence (the golden traces use
// u_k = fmod(k * 0.6180339887498949, 1), COMPONENTS.md §7.4).
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <random>
#include <string_view>

namespace rlbridge {

class Rng {
 public:
  virtual ~Rng() = default;
  // Uniform in [0, 1).
  virtual double NextDouble() = 0;
  // floor(u * n) for one u = NextDouble(): the mapping dotRL's System.Random.Next(n) uses, so a
  // scripted u sequence gives the same integers as the golden traces. n must be positive.
  int NextInt(int n);
};

// std::mt19937_64 seeded through std::seed_seq from (master seed, stream name). Both algorithms are
// fixed by the C++ standard, and NextDouble takes the top 53 bits itself instead of using
// std::uniform_real_distribution (whose algorithm is implementation-defined), so the streams are the
// same on every standard library.
class SeededRng final : public Rng {
 public:
  SeededRng(std::uint64_t master_seed, std::string_view stream_name);
  double NextDouble() override;

 private:
  std::mt19937_64 engine_;
};

// Makes the stream for a name ("agent", "environment", "presentation.environment", ...).
using RngFactory = std::function<std::unique_ptr<Rng>(std::string_view stream_name)>;

RngFactory SeededRngFactory(std::uint64_t master_seed);

}  // namespace rlbridge
