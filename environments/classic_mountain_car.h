// MountainCar-v0, Gymnasium's mountain car (gymnasium/envs/classic_control/mountain_car.py, Gymnasium
// 1.4): Moore (1990), "Efficient memory-based learning for robot control"; the hill is sin(3p). Unlike
// dotRL's mountain-car (environments/mountain_car.h), its goal may demand a velocity (goal_velocity)
// and its starts are Gymnasium's. A step gives Gymnasium's observation, reward and termination bit
// for bit from the same state.
//
// * The state is Gymnasium's float64 (p, v); the observation is it rounded to float32.
// * Actions 0 (push left), 1 (coast), 2 (push right); others are refused (std::invalid_argument).
// * Truncation is the experiment's step limit (classic_control::kMountainCarStepLimit = 200).
// * Starts: p uniform in [-0.6, -0.4), v = 0, drawn from the experiment's stream, or from NumPy's
//   generator as Gymnasium's reset(seed=s) after SeedLikeGymnasium(s) or the gymnasium_seed parameter.
#pragma once

#include <cstdint>
#include <span>

#include "core/component.h"
#include "environments/classic_control.h"

namespace rlbridge {

class MountainCarV0 final : public Environment<double, int> {
 public:
  static constexpr double kMinPosition = -1.2, kMaxPosition = 0.6;  // position units
  static constexpr double kMaxSpeed = 0.07;                          // position units per step
  static constexpr double kGoalPosition = 0.5;
  static constexpr double kForce = 0.001, kGravity = 0.0025;         // velocity change per step
  static constexpr double kStartLow = -0.6, kStartHigh = -0.4;

  MountainCarV0();
  EnvironmentDescription<double, int> Description() const override;
  void StartEpisode() override;
  double PerformAction(const Action<int>& action) override;
  void ParametersChanged() override;

  // The next StartEpisode draws as Gymnasium's reset(seed=seed); later ones as its reset().
  void SeedLikeGymnasium(std::uint64_t seed) { start_.Seed(seed); }
  // Test and tooling only (the oracle): sets [p, v] as `env.unwrapped.state = ...` does and starts a
  // fresh episode there. Throws std::invalid_argument for another length.
  void SetState(std::span<const double> state);
  double Position() const { return position_; }
  double Velocity() const { return velocity_; }

 private:
  void Observe();

  Parameter<double> goal_velocity_{this, "goal_velocity", 0.0, "Gymnasium's option: the goal also needs v ≥ this",
                                   Changeable::kBeforeStart};
  Parameter<int> gymnasium_seed_{this, "gymnasium_seed", -1, {-1, {}},
                                 "seed the starts as Gymnasium's reset(seed=...); -1 draws them from the experiment's stream",
                                 Changeable::kBeforeStart};
  Parameter<double> discount_factor_{this, "discount_factor", 1.0, {0, 1}, "discount factor (Gymnasium has none)",
                                     Changeable::kBeforeStart};

  double position_ = 0, velocity_ = 0;
  int applied_seed_ = -1;
  classic_control::StartDraws start_;
};

}  // namespace rlbridge
