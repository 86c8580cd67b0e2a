// MountainCarContinuous-v0, Gymnasium's continuous mountain car
// (gymnasium/envs/classic_control/continuous_mountain_car.py, Gymnasium 1.4, after Arnaud de
// Broissia): a force in [-1, 1], a goal at 0.45, reward 100 at the goal minus 0.1·a² per step.
// A step gives Gymnasium's observation, reward and termination bit for bit from the same state.
//
// * Gymnasium keeps this state as np.float32 after each step but as float64 after a reset, and its
//   arithmetic mixes float32, float64 and Python floats (NumPy 2's promotion rules, NEP 50). The
//   step follows each operation's type; a state set or drawn at a start is float64 until the first
//   step, as in Gymnasium.
// * The action is taken as np.float32 (the dtype of Gymnasium's action Box): a double action is
//   first rounded to float32. The force is clipped to [-1, 1]; the reward uses the unclipped action.
// * Truncation is the experiment's step limit (classic_control::kMountainCarContinuousStepLimit = 999).
// * Starts: p uniform in [-0.6, -0.4), v = 0, drawn from the experiment's stream, or from NumPy's
//   generator as Gymnasium's reset(seed=s) after SeedLikeGymnasium(s) or the gymnasium_seed parameter.
#pragma once

#include <cstdint>
#include <span>

#include "core/component.h"
#include "environments/classic_control.h"

namespace rlbridge {

class MountainCarContinuousV0 final : public Environment<double, double> {
 public:
  static constexpr double kMinAction = -1.0, kMaxAction = 1.0;
  static constexpr double kMinPosition = -1.2, kMaxPosition = 0.6;
  static constexpr double kMaxSpeed = 0.07;
  static constexpr double kGoalPosition = 0.45;
  static constexpr double kPower = 0.0015;
  static constexpr double kStartLow = -0.6, kStartHigh = -0.4;

  MountainCarContinuousV0();
  EnvironmentDescription<double, double> Description() const override;
  void StartEpisode() override;
  double PerformAction(const Action<double>& action) override;
  void ParametersChanged() override;

  // The next StartEpisode draws as Gymnasium's reset(seed=seed); later ones as its reset().
  void SeedLikeGymnasium(std::uint64_t seed) { start_.Seed(seed); }
  // Test and tooling only (the oracle): sets a float64 [p, v] as `env.unwrapped.state =
  // np.array(...)` does and starts a fresh episode there. Throws std::invalid_argument for another length.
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
  bool float32_state_ = false;  // Gymnasium's state array is float32 (after a step), not float64
  int applied_seed_ = -1;
  classic_control::StartDraws start_;
};

}  // namespace rlbridge
