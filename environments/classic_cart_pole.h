// CartPole-v1, Gymnasium's cart-pole (gymnasium/envs/classic_control/cartpole.py, Gymnasium 1.4):
// Barto, Sutton & Anderson (1983), "Neuronlike adaptive elements that can solve difficult learning
// control problems", with Florian's (2007) equations, stepped by explicit Euler as Gymnasium does.
// A step gives Gymnasium's observation, reward and termination bit for bit from the same state.
//
// * The state is Gymnasium's float64 [x, ẋ, θ, θ̇]; the observation is it rounded to float32 (what
//   Gymnasium returns), held as doubles.
// * Actions 0 (push left) and 1 (push right); others are refused (std::invalid_argument).
// * Truncation is the experiment's step limit (classic_control::kCartPoleStepLimit = 500).
// * Starts: each of the four values uniform in [-0.05, 0.05), drawn from the experiment's stream, or
//   from NumPy's generator as Gymnasium's reset(seed=s) after SeedLikeGymnasium(s) or the
//   gymnasium_seed parameter.
#pragma once

#include <cstdint>
#include <numbers>
#include <span>

#include "core/component.h"
#include "environments/classic_control.h"

namespace rlbridge {

class CartPoleV1 final : public Environment<double, int> {
 public:
  static constexpr double kGravity = 9.8;         // m/s²
  static constexpr double kMassCart = 1.0;        // kg
  static constexpr double kMassPole = 0.1;        // kg
  static constexpr double kTotalMass = kMassPole + kMassCart;
  static constexpr double kHalfLength = 0.5;      // m, half the pole's length
  static constexpr double kPoleMassLength = kMassPole * kHalfLength;
  static constexpr double kForce = 10.0;          // N
  static constexpr double kTau = 0.02;            // s per step
  static constexpr double kThetaThreshold = 12 * 2 * std::numbers::pi / 360;  // rad, as Gymnasium computes it
  static constexpr double kXThreshold = 2.4;      // m
  static constexpr double kStartBound = 0.05;     // the start values are uniform in ±this

  CartPoleV1();
  EnvironmentDescription<double, int> Description() const override;
  void StartEpisode() override;
  double PerformAction(const Action<int>& action) override;
  void ParametersChanged() override;

  // The next StartEpisode draws as Gymnasium's reset(seed=seed); later ones as its reset().
  void SeedLikeGymnasium(std::uint64_t seed) { start_.Seed(seed); }
  // Test and tooling only (the oracle): sets [x, ẋ, θ, θ̇] as `env.unwrapped.state = ...` does, and
  // starts a fresh episode there. Throws std::invalid_argument for another length.
  void SetState(std::span<const double> state);
  double X() const { return x_; }
  double Theta() const { return theta_; }

 private:
  void Observe();

  Parameter<bool> sutton_barto_reward_{this, "sutton_barto_reward", false,
                                       "Gymnasium's option: reward 0 per step and -1 at termination",
                                       Changeable::kBeforeStart};
  Parameter<int> gymnasium_seed_{this, "gymnasium_seed", -1, {-1, {}},
                                 "seed the starts as Gymnasium's reset(seed=...); -1 draws them from the experiment's stream",
                                 Changeable::kBeforeStart};
  Parameter<double> discount_factor_{this, "discount_factor", 1.0, {0, 1}, "discount factor (Gymnasium has none)",
                                     Changeable::kBeforeStart};

  double x_ = 0, x_dot_ = 0, theta_ = 0, theta_dot_ = 0;
  bool terminated_before_ = false;  // Gymnasium's steps_beyond_terminated is not None
  int applied_seed_ = -1;
  classic_control::StartDraws start_;
};

}  // namespace rlbridge
