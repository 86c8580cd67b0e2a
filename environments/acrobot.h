// Acrobot (dotRL Acrobot, COMPONENTS.md §4.2): a two-link pendulum hanging from a passive joint,
// driven only by a torque of ±force at the elbow, is to swing its tip up. Equations of motion of
// Spong (1995), "The swing up control problem for the Acrobot", IEEE Control Systems 15(1), in
// dotRL's convention: gravity acts along sin θ, so θ1 = 3π/2 hangs down and the tip's
// height is l1 sin θ1 + l2 sin(θ1 + θ2); θ2 is relative to link 1; both joints have viscous damping.
//
// Decisions (COMPONENTS.md §8):
// * #5, reward: dotRL paid -l1 cos θ1 - l2 cos(θ1+θ2) - 0.01 (θ1'² + θ2'²), whose first terms are,
//   under its own dynamics, the tip's horizontal coordinate, not its height. reward=height
//   (default) pays the tip's height l1 sin θ1 + l2 sin(θ1+θ2) with the same velocity cost;
//   reward=dotrl is dotRL's.
// * #4, start_velocities: dotRL's StartEpisode drew new angles but kept the previous episode's
//   velocities. zero (default) starts at rest; carried is dotRL's.
// * integrator=rk4 (default) integrates with numerics::Rk4Step, rk4_steps steps per
//   external_discretization, over the observation itself (sin θ1, cos θ1, θ1', sin θ2, cos θ2,
//   θ2'): the angles are points on the unit circle (renormalised after each action), so a step
//   evaluates no sine. With the default 4 steps a control step lands ~100x closer to the converged
//   solution than dotRL's scheme, for 16 evaluations of the equations where dotRL's makes 21, each
//   with two sines and cosines (acrobot_test.cc measures both); rk4_steps=2 halves the work and is
//   still ~6x closer. integrator=dotrl is dotRL's scheme for the golden traces: floor(ext/int) + 1
//   equal substeps of θ += θ' dt + θ'' dt²/2, θ' += θ'' dt with the accelerations at the substep's
//   start. The mass matrix is solved by Cramer's rule (numerics::Solve2x2), not dotRL's inverse.
// * damping is a parameter (dotRL fixed the viscous coefficient at 0.1), so that the frictionless
//   model can be checked for energy conservation.
// * Masses and inertias must be positive and lengths non-negative (dotRL allowed [-100, 100],
//   where the mass matrix can be singular); an action outside 0..1 is refused (dotRL read any value
//   other than 1 as -force).
// * The description bounds sines and cosines by ±1 and leaves the velocities, and hence the
//   reward's minimum, unbounded (unknown), as dotRL did; dotRL described no bounds at all, so it
//   could not be served over RL-Glue (golden/taskspec_strings.txt).
#pragma once

#include <Eigen/Core>

#include "core/component.h"

namespace rlbridge {

class Acrobot final : public Environment<double, int> {
 public:
  static constexpr double kVelocityCost = 0.01;  // reward per (rad/s)² of each joint's speed
  static constexpr int kStateDimensions = 6;
  enum class Integrator { kRk4, kDotRL };
  enum class Reward { kHeight, kDotRL };
  enum class StartVelocities { kZero, kCarried };
  // (sin θ1, cos θ1, θ1' [rad/s], sin θ2, cos θ2, θ2' [rad/s]): also the observation.
  using Vector = Eigen::Matrix<double, kStateDimensions, 1>;

  Acrobot();
  EnvironmentDescription<double, int> Description() const override;
  // Draws θ1, then θ2, uniformly in [0, 2π).
  void StartEpisode() override;
  double PerformAction(const Action<int>& action) override;
  void ParametersChanged() override;

  // Sets the angles (rad) and velocities (rad/s) directly, drawing nothing.
  void PlaceAt(double theta1, double theta1_dot, double theta2, double theta2_dot);
  // Kinetic plus potential energy (J, potential zero at the pivot); without damping it changes
  // only by the elbow torque's work.
  double Energy() const;
  double TipHeight() const;
  const Vector& PhysicalState() const { return state_; }

 private:
  struct Coefficients {
    double torque, d11, d22, d12, b, gravity1, gravity2, damping;
  };
  Coefficients MakeCoefficients(double torque) const;
  static Vector Derivative(const Vector& y, const Coefficients& k);
  void StepDotRL(const Coefficients& k);
  void Observe();

  Parameter<double> discount_factor_{this, "discount_factor", 0.9, {0, 1}, "discount factor",
                                     Changeable::kBeforeStart};
  Parameter<double> force_{this, "force", 1, {1, 100}, "torque (N·m) at the elbow: action 1 is +force, 0 is -force"};
  Parameter<double> external_discretization_{this, "external_discretization", 0.2, {1e-4, 1},
                                             "time (s) between actions"};
  Parameter<double> internal_discretization_{this, "internal_discretization", 0.01, {1e-4, 1},
                                             "largest substep (s) of the dotrl integrator"};
  Parameter<double> l_x_{this, "l_x", 1, {0, 100}, "length of link 1 (m)"};
  Parameter<double> l_y_{this, "l_y", 1, {0, 100}, "length of link 2 (m)"};
  Parameter<double> lc_x_{this, "lc_x", 0.5, {0, 100}, "distance (m) from the pivot to link 1's centre of mass"};
  Parameter<double> lc_y_{this, "lc_y", 0.5, {0, 100}, "distance (m) from the elbow to link 2's centre of mass"};
  Parameter<double> m_x_{this, "m_x", 1, {1e-3, 100}, "mass of link 1 (kg)"};
  Parameter<double> m_y_{this, "m_y", 1, {1e-3, 100}, "mass of link 2 (kg)"};
  Parameter<double> i_x_{this, "i_x", 1, {1e-3, 100}, "moment of inertia of link 1 about its centre (kg·m²)"};
  Parameter<double> i_y_{this, "i_y", 1, {1e-3, 100}, "moment of inertia of link 2 about its centre (kg·m²)"};
  Parameter<double> g_{this, "g", 9.81, {0, 100}, "gravity (m/s²)"};
  Parameter<double> damping_{this, "damping", 0.1, {0, 100},
                             "viscous damping (N·m·s) at both joints (dotRL: fixed 0.1)"};
  Choice<Integrator> integrator_{this,
                                 "integrator",
                                 Integrator::kRk4,
                                 {{"rk4", Integrator::kRk4}, {"dotrl", Integrator::kDotRL}},
                                 "rk4: Runge-Kutta 4 (rk4_steps per action); dotrl: dotRL's Taylor substeps "
                                 "(golden traces)",
                                 Changeable::kBeforeStart};
  Parameter<int> rk4_steps_{this, "rk4_steps", 4, {1, 1000}, "Runge-Kutta 4 steps per external_discretization"};
  Choice<Reward> reward_{this,
                         "reward",
                         Reward::kHeight,
                         {{"height", Reward::kHeight}, {"dotrl", Reward::kDotRL}},
                         "pay the tip's height, or dotRL's -l1 cos θ1 - l2 cos(θ1+θ2) (§8 #5); both less "
                         "0.01 per (rad/s)²"};
  Choice<StartVelocities> start_velocities_{this,
                                            "start_velocities",
                                            StartVelocities::kZero,
                                            {{"zero", StartVelocities::kZero}, {"carried", StartVelocities::kCarried}},
                                            "start episodes at rest, or keep the last velocities as dotRL (§8 #4)"};

  Vector state_ = Vector::Zero();
  double theta1_ = 0, theta2_ = 0;  // the angles themselves, kept only by the dotrl integrator
  double tip_height_ = 0;
};

}  // namespace rlbridge
