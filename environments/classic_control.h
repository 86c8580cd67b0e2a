// Shared pieces of the five Gymnasium classic-control environments (CartPole-v1, MountainCar-v0,
// MountainCarContinuous-v0, Acrobot-v1, Pendulum-v1; gymnasium/envs/classic_control/, Gymnasium 1.4):
// their time limits, the arithmetic helpers that make a step equal Gymnasium's bit for bit, and the
// Gymnasium-style start-of-episode draws.
//
// Truncation is not the environment's: Gymnasium's TimeLimit wrapper cuts an episode after
// GymnasiumStepLimit(name) steps, which in rlbridge is the experiment's step limit. The Python side
// reads the limits from here.
#pragma once

#include <cmath>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string_view>

#include "core/rng.h"
#include "environments/numerics/numpy_random.h"

namespace rlbridge::classic_control {

// max_episode_steps of Gymnasium's registrations (gymnasium/envs/__init__.py).
inline constexpr int kCartPoleStepLimit = 500;
inline constexpr int kMountainCarStepLimit = 200;
inline constexpr int kMountainCarContinuousStepLimit = 999;
inline constexpr int kAcrobotStepLimit = 500;
inline constexpr int kPendulumStepLimit = 200;

// The step limit of a classic-control environment by its rlbridge (= Gymnasium) name; nullopt for others.
constexpr std::optional<int> GymnasiumStepLimit(std::string_view name) {
  if (name == "CartPole-v1") return kCartPoleStepLimit;
  if (name == "MountainCar-v0") return kMountainCarStepLimit;
  if (name == "MountainCarContinuous-v0") return kMountainCarContinuousStepLimit;
  if (name == "Acrobot-v1") return kAcrobotStepLimit;
  if (name == "Pendulum-v1") return kPendulumStepLimit;
  return std::nullopt;
}

// Python's x ** y on a float or numpy scalar calls the C library's pow, which for y = 2 is not always
// x * x (glibc differs from x * x in about 1 in 1000 cases). GCC rewrites pow(x, 2.0) into x * x, so
// the exponent is hidden from the optimiser: the call then is the same libm call NumPy makes.
inline double PythonPow(double x, double y) {
  asm("" : "+m"(y));
  return std::pow(x, y);
}
// numpy.float32 ** 2: the C library's powf.
inline float NumpyPowF(float x, float y) {
  asm("" : "+m"(y));
  return std::pow(x, y);
}

// Python's (and numpy.float64's) a % b: the remainder takes the sign of b.
inline double PythonRemainder(double a, double b) {
  double mod = std::fmod(a, b);
  if (b == 0) return mod;
  if (mod != 0) {
    if ((b < 0) != (mod < 0)) mod += b;
  } else {
    mod = std::copysign(0.0, b);
  }
  return mod;
}

// The observation Gymnasium returns: np.float32 values, held as doubles.
inline double Float32(double x) { return static_cast<double>(static_cast<float>(x)); }

// Where an episode's start is drawn from. Unseeded, the draws come from the experiment's stream (the
// platform's seeding). After Seed(s), they come from NumPy's generator seeded as Gymnasium's
// reset(seed=s) seeds it, and continue as its later reset() calls do, so a Gymnasium run and an
// rlbridge run from the same seed start every episode in the same state.
class StartDraws {
 public:
  void Seed(std::uint64_t seed) { generator_.emplace(seed); }
  bool Seeded() const { return generator_.has_value(); }
  // One Generator.uniform(low, high) draw; `stream` is the experiment's (Component::BoundRng()).
  double Uniform(Rng* stream, double low, double high) {
    if (generator_) return generator_->Uniform(low, high);
    if (!stream) throw std::logic_error("a classic-control environment started an episode unseeded and unbound");
    return low + (high - low) * stream->NextDouble();
  }

 private:
  std::optional<numpy_random::Pcg64> generator_;
};

}  // namespace rlbridge::classic_control
