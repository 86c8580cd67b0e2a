// Robot weightlifting (dotRL RobotWeightlifting, COMPONENTS.md §4.9): a planar three-link arm with
// unit links and point masses 1, 1 and m = load + 0.5 at the link ends, mounted at the origin under a
// crossbeam, lifts its load from hanging (θ = (0, -π/2, -π/2)) towards upright (π/2, 0, 0) with
// three joint torques, without hitting the rig. After Rosenstein & Barto (2001), "Robot
// weightlifting by direct policy search" (IJCAI), §4.
//
// Decisions:
// * §8 #13, max_tau: dotRL's default of 1 N·m cannot lift the arm against gravity (about 45 N·m at
//   the shoulder) although the actions are described as ±50. The default is now 50, so the described
//   action space is the one that acts; max_tau=1 restores dotRL (the golden traces and the agents'
//   traces use it). Torques beyond ±max_tau are clipped and pay tau_penalty per N·m clipped off.
// * §8 #14, reward_range: dotRL describes rewards as (-4, 4) while the reward reaches 10 at the goal
//   pose and -crush_penalty at a crash. reward_range=actual (default) describes the range the
//   reward can take with the current parameters (bounds derived in Description()); dotrl gives
//   dotRL's (-4, 4).
// * integrator=rk4 (default) integrates with numerics::Rk4Step, rk4_steps steps per
//   external_discretization. With the default 10 (40 evaluations per action, dotRL's scheme makes
//   50) a zero-torque fall of the heavy load keeps its energy to 1e-4 relative, where dotRL's
//   scheme drifts by 5 % (robot_weightlifting_test.cc). integrator=dotrl is dotRL's scheme for the golden traces: substeps of
//   internal_discretization with θ += θ' dt + θ'' dt²/2, θ' += θ'' dt (accelerations at the
//   substep's start), dotRL's loop `t = 0; while t < ext: dt = min(int, ext - t); ...; t += int`.
// * The mass matrix is solved by LDLT (numerics::SolveSymmetric), not dotRL's LU: it is symmetric
//   positive definite, and the results agree to ~1e-15.
// * An action with a NaN or infinite torque is refused (std::invalid_argument): clipping cannot give
//   it a meaning and its penalty would be NaN or infinite. dotRL propagated it.
// * As in dotRL, a state that became NaN is replaced by θ = 100, θ' = 0, which the crash test ends.
#pragma once

#include <Eigen/Core>

#include "core/component.h"

namespace rlbridge {

class RobotWeightlifting final : public Environment<double, double> {
 public:
  static constexpr double kG = 9.81;             // m/s²
  static constexpr double kDescribedTorque = 50;  // N·m: the action space is ±50 on each joint
  static constexpr double kGoalAngle = 5 * 3.141592653589793 / 180;  // rad: goal tolerance per joint
  static constexpr double kGoalSpeed = 0.5;       // rad/s: goal tolerance per joint
  static constexpr double kNaNAngle = 100;        // rad: where a NaN state is put (dotRL)
  enum class Integrator { kRk4, kDotRL };
  enum class RewardRange { kActual, kDotRL };
  // (θ1, θ2, θ3 [rad, relative joint angles, θ1 from +x], θ1', θ2', θ3' [rad/s]).
  using Vector = Eigen::Matrix<double, 6, 1>;

  RobotWeightlifting();
  EnvironmentDescription<double, double> Description() const override;
  // Draws one number and discards it (dotRL does), then the load: min_load or max_load, even odds.
  void StartEpisode() override;
  double PerformAction(const Action<double>& action) override;

  // The start pose with a chosen load (kg), drawing nothing.
  void StartEpisodeWithLoad(double load);
  double Load() const { return load_; }
  // Kinetic plus potential energy (J, potential zero at the mount); conserved under zero torque.
  double Energy() const;
  const Vector& JointState() const { return state_; }

 private:
  Vector Derivative(const Vector& y, const Eigen::Vector3d& torque) const;
  Eigen::Matrix3d MassMatrix(const Vector& y) const;
  // dotRL's IsStateOK: every |θ_i| <= max_arc and the last link crosses neither the rig nor link 1.
  bool StateIsOk() const;
  bool AtGoal() const;
  double StandardReward() const;
  void Observe();

  Parameter<double> max_arc_{this, "max_arc", 5 * 3.141592653589793 / 6, {0, 3.141592653589793},
                             "largest |joint angle| (rad) before a crash"};
  Parameter<double> crush_penalty_{this, "crush_penalty", 100, {0, 1e4}, "penalty for a crash (ends the episode)"};
  Parameter<double> tau_penalty_{this, "tau_penalty", 0.025, {0, 100},
                                 "penalty per N·m of requested torque beyond ±max_tau"};
  Parameter<double> goal_reward_{this, "goal_reward", 0, {0, 100}, "reward for reaching the goal (with goal_works)"};
  Parameter<bool> goal_works_{this, "goal_works", false, "reaching upright and still ends the episode with goal_reward"};
  Parameter<double> min_load_{this, "min_load", 0, {0, 3}, "the lighter of the two loads (kg)"};
  Parameter<double> max_load_{this, "max_load", 3, {3, 6}, "the heavier of the two loads (kg)"};
  Parameter<double> max_tau_{this, "max_tau", kDescribedTorque, {0, 100},
                             "largest torque (N·m) a joint applies; dotRL's default was 1 (§8 #13)"};
  Parameter<double> external_discretization_{this, "external_discretization", 0.05, {0.001, 0.2},
                                             "time (s) between actions"};
  Parameter<double> internal_discretization_{this, "internal_discretization", 0.001, {0.001, 0.2},
                                             "substep (s) of the dotrl integrator"};
  Parameter<double> discount_factor_{this, "discount_factor", 0.9, {0, 1}, "discount factor (dotRL: fixed 0.9)",
                                     Changeable::kBeforeStart};
  Choice<Integrator> integrator_{this,
                                 "integrator",
                                 Integrator::kRk4,
                                 {{"rk4", Integrator::kRk4}, {"dotrl", Integrator::kDotRL}},
                                 "rk4: Runge-Kutta 4 (rk4_steps per action); dotrl: dotRL's Taylor substeps of "
                                 "internal_discretization (golden traces)",
                                 Changeable::kBeforeStart};
  Parameter<int> rk4_steps_{this, "rk4_steps", 10, {1, 1000}, "Runge-Kutta 4 steps per external_discretization"};
  Choice<RewardRange> reward_range_{this,
                                    "reward_range",
                                    RewardRange::kActual,
                                    {{"actual", RewardRange::kActual}, {"dotrl", RewardRange::kDotRL}},
                                    "reward bounds described: actual ones, or dotRL's (-4, 4) (§8 #14)",
                                    Changeable::kBeforeStart};

  Vector state_ = Vector::Zero();
  double load_ = 0;
  double tip_height_ = 0;
};

}  // namespace rlbridge
