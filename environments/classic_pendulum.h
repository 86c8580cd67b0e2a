// Pendulum-v1, Gymnasium's inverted pendulum swing-up (gymnasium/envs/classic_control/pendulum.py,
// Gymnasium 1.4): a rod of mass m and length l on a motor of torque at most 2; θ = 0 is upright,
// the cost is θ² + 0.1 θ̇² + 0.001 u² per step, and no episode ever terminates. A step gives
// Gymnasium's observation and reward bit for bit from the same state.
//
// * The state is float64 [θ, θ̇] (θ unwrapped, θ̇ clipped to ±8); the observation is
//   [cos θ, sin θ, θ̇] rounded to float32.
// * The action is taken as np.float32 (the dtype of Gymnasium's action Box: a double is first
//   rounded to float32) and clipped to ±2; NumPy 2 then computes 3.0·u and 0.001·u² in float32, and
//   so does this step.
// * Truncation is the experiment's step limit (classic_control::kPendulumStepLimit = 200).
// * Starts: θ uniform in [-π, π), θ̇ in [-1, 1), drawn from the experiment's stream, or from NumPy's
//   generator as Gymnasium's reset(seed=s) after SeedLikeGymnasium(s) or the gymnasium_seed parameter.
#pragma once

#include <cstdint>
#include <span>

#include "core/component.h"
#include "environments/classic_control.h"

namespace rlbridge {

class PendulumV1 final : public Environment<double, double> {
 public:
  static constexpr double kMaxSpeed = 8;       // rad/s
  static constexpr double kMaxTorque = 2.0;    // N m
  static constexpr double kDt = 0.05;          // s per step
  static constexpr double kMass = 1.0;         // kg
  static constexpr double kLength = 1.0;       // m
  static constexpr double kStartVelocity = 1.0;  // the start θ̇ is uniform in ±this (θ in ±π)

  PendulumV1();
  EnvironmentDescription<double, double> Description() const override;
  void StartEpisode() override;
  double PerformAction(const Action<double>& action) override;
  void ParametersChanged() override;

  // The next StartEpisode draws as Gymnasium's reset(seed=seed); later ones as its reset().
  void SeedLikeGymnasium(std::uint64_t seed) { start_.Seed(seed); }
  // Test and tooling only (the oracle): sets [θ, θ̇] as `env.unwrapped.state = ...` does and starts
  // a fresh episode there. Throws std::invalid_argument for another length.
  void SetState(std::span<const double> state);
  double Angle() const { return theta_; }
  double LastTorque() const { return last_torque_; }

 private:
  void Observe();

  Parameter<double> g_{this, "g", 10.0, "Gymnasium's option: the acceleration of gravity (m/s²)", Changeable::kBeforeStart};
  Parameter<int> gymnasium_seed_{this, "gymnasium_seed", -1, {-1, {}},
                                 "seed the starts as Gymnasium's reset(seed=...); -1 draws them from the experiment's stream",
                                 Changeable::kBeforeStart};
  Parameter<double> discount_factor_{this, "discount_factor", 1.0, {0, 1}, "discount factor (Gymnasium has none)",
                                     Changeable::kBeforeStart};

  double theta_ = 0, theta_dot_ = 0;
  double last_torque_ = 0;  // for the presenter, as Gymnasium's last_u
  int applied_seed_ = -1;
  classic_control::StartDraws start_;
};

}  // namespace rlbridge
