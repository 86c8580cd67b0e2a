// Acrobot-v1, Gymnasium's acrobot (gymnasium/envs/classic_control/acrobot.py, Gymnasium 1.4, from
// RLPy): Sutton (1996), "Generalization in reinforcement learning: successful examples using sparse
// coarse coding", and Sutton & Barto's book (2018, §16.3) for the "book" dynamics; "nips" drops the
// θ̇1² term as the 1996 paper did. θ1 = 0 hangs down; the episode ends when the tip rises more than
// one link above the pivot. A step gives Gymnasium's observation, reward and termination bit for
// bit from the same state.
//
// * Integration is acrobot.py's own rk4 (one classic Runge-Kutta step of dt = 0.2 over the state
//   augmented with the torque), not numerics::Rk4Step, with the same operations in the same order;
//   x ** 2 is the C library's pow as Python's is (classic_control::PythonPow).
// * The state is float64 [θ1, θ2, θ̇1, θ̇2] (angles wrapped to [-π, π], velocities bounded by 4π and
//   9π); the observation is [cos θ1, sin θ1, cos θ2, sin θ2, θ̇1, θ̇2] rounded to float32.
// * Actions 0, 1, 2 are torques -1, 0, +1; others are refused (std::invalid_argument). Gymnasium's
//   torque noise (a class attribute, 0 by default) is not reproduced.
// * Truncation is the experiment's step limit (classic_control::kAcrobotStepLimit = 500).
// * Starts: four values uniform in [-0.1, 0.1) rounded to float32 (Gymnasium's .astype(np.float32)),
//   drawn from the experiment's stream, or from NumPy's generator as Gymnasium's reset(seed=s) after
//   SeedLikeGymnasium(s) or the gymnasium_seed parameter.
#pragma once

#include <array>
#include <cstdint>
#include <numbers>
#include <span>

#include "core/component.h"
#include "environments/classic_control.h"

namespace rlbridge {

class AcrobotV1 final : public Environment<double, int> {
 public:
  static constexpr double kDt = 0.2;                        // s per step
  static constexpr double kLinkLength1 = 1.0, kLinkLength2 = 1.0;  // m
  static constexpr double kLinkMass1 = 1.0, kLinkMass2 = 1.0;      // kg
  static constexpr double kLinkComPos1 = 0.5, kLinkComPos2 = 0.5;  // m, pivot to centre of mass
  static constexpr double kLinkMoi = 1.0;                   // kg m², both links
  static constexpr double kGravity = 9.8;                   // m/s²
  static constexpr double kMaxVel1 = 4 * std::numbers::pi, kMaxVel2 = 9 * std::numbers::pi;  // rad/s
  static constexpr double kStartBound = 0.1;
  enum class Dynamics { kBook, kNips };

  AcrobotV1();
  EnvironmentDescription<double, int> Description() const override;
  void StartEpisode() override;
  double PerformAction(const Action<int>& action) override;
  void ParametersChanged() override;

  // The next StartEpisode draws as Gymnasium's reset(seed=seed); later ones as its reset().
  void SeedLikeGymnasium(std::uint64_t seed) { start_.Seed(seed); }
  // Test and tooling only (the oracle): sets [θ1, θ2, θ̇1, θ̇2] as `env.unwrapped.state = ...` does
  // and starts a fresh episode there. Throws std::invalid_argument for another length.
  void SetState(std::span<const double> state);
  const std::array<double, 4>& InternalState() const { return state_; }

 private:
  using Augmented = std::array<double, 5>;  // θ1, θ2, θ̇1, θ̇2, torque
  Augmented Derivative(const Augmented& s) const;
  void Observe();

  Choice<Dynamics> book_or_nips_{this,
                                 "book_or_nips",
                                 Dynamics::kBook,
                                 {{"book", Dynamics::kBook}, {"nips", Dynamics::kNips}},
                                 "Gymnasium's option: the book's dynamics or the 1996 paper's",
                                 Changeable::kBeforeStart};
  Parameter<int> gymnasium_seed_{this, "gymnasium_seed", -1, {-1, {}},
                                 "seed the starts as Gymnasium's reset(seed=...); -1 draws them from the experiment's stream",
                                 Changeable::kBeforeStart};
  Parameter<double> discount_factor_{this, "discount_factor", 1.0, {0, 1}, "discount factor (Gymnasium has none)",
                                     Changeable::kBeforeStart};

  std::array<double, 4> state_{};
  int applied_seed_ = -1;
  classic_control::StartDraws start_;
};

}  // namespace rlbridge
