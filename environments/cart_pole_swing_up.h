// Cart-pole swing-up (dotRL CartPoleSwingUp, COMPONENTS.md §4.1): swing a pole hanging from a cart
// up and balance it, pushing the cart with one of four forces, on a track of limited length.
// Dynamics: Barto, Sutton & Anderson (1983) with friction, as corrected by Florian (2007), eqs. (21)
// and (22); the swing-up task after Doya (2000), "Reinforcement learning in continuous time and space".
//
// Decisions (no COMPONENTS.md §8 quirk concerns this environment):
// * integrator=rk4 (default) integrates the equations with numerics::Rk4Step, rk4_steps steps per
//   0.1 s control interval, over the state (x, x', sin θ, cos θ, θ'): the angle is carried as a
//   point on the unit circle (renormalised after each control step), so no step evaluates a sine.
//   With the default 2 steps a control step lands ~60x closer to the converged solution than with
//   dotRL's scheme (cart_pole_swing_up_test.cc measures both), for 8 evaluations of the equations
//   where dotRL's scheme makes 11, each with a sine and a cosine.
// * integrator=dotrl is dotRL's own scheme, kept to reproduce the golden traces: 0.01 s substeps,
//   x += x' dt + x'' dt²/2 then x' += x'' dt with the accelerations from the substep's start, and
//   dotRL's loop `t = 0; while t < 0.1: dt = min(0.01, 0.1 - t); ...; t += 0.01`, which runs 11
//   times (the last dt is 1.4e-17) because of rounding.
// * An action outside 0..3 is refused (std::invalid_argument); dotRL indexed an array with it.
// * The reward's lower bound is described as -boundry_penalty (dotRL wrote -100 whatever the
//   penalty); with the defaults the description and the Task Spec are dotRL's.
// * m_p and l must be positive (dotRL allowed 0, and the pole friction divides by m_p l).
#pragma once

#include <Eigen/Core>

#include "core/component.h"

namespace rlbridge {

class CartPoleSwingUp final : public Environment<double, int> {
 public:
  static constexpr double kControlInterval = 0.1;   // s between actions
  static constexpr double kDotRLSubstep = 0.01;     // s, dotRL's inner step
  static constexpr double kForces[4] = {-5, -0.1, 0.1, 5};  // N on the cart, by action
  static constexpr double kRewardSpinLimit = 6.283185307179586;  // rad/s: |θ'| >= 2π pays -1
  static constexpr int kStateDimensions = 5;        // x, x', sin θ, cos θ, θ'
  enum class Integrator { kRk4, kDotRL };
  // (x [m], x' [m/s], sin θ, cos θ, θ' [rad/s]); θ = 0 is upright, θ = π hanging.
  using Vector = Eigen::Matrix<double, kStateDimensions, 1>;

  CartPoleSwingUp();
  EnvironmentDescription<double, int> Description() const override;
  void StartEpisode() override;
  double PerformAction(const Action<int>& action) override;
  void ParametersChanged() override;

  // dotRL's StartEpisodeInDefinedState: x [m], x' [m/s], θ [rad from upright], θ' [rad/s].
  void StartEpisodeAt(double x, double x_dot, double theta, double theta_dot);
  // θ in [0, 2π), 0 upright.
  double PoleAngle() const;
  // Mechanical energy (J), potential zero at the pivot's height: changes only by the work of the
  // force and of friction (1/2 M x'² + m l x' θ' cos θ + 2/3 m l² θ'² + m g l cos θ).
  double Energy() const;
  const Vector& PhysicalState() const { return state_; }

 private:
  // The parameters as the equations of motion use them, for one force (N).
  struct Coefficients {
    double force, g, mic, inverse_mass, ml, mip_over_ml, four_thirds_l, ml_over_mass;
  };
  Coefficients MakeCoefficients(double force) const;
  // (x', x'', d/dt sin θ, d/dt cos θ, θ'') (eqs. 21 and 22 of Florian 2007).
  static Vector Derivative(const Vector& y, const Coefficients& k);
  void StepDotRL(const Coefficients& k);
  double AngleOnCircle() const;  // atan2(sin θ, cos θ) in [0, 2π)
  void Observe();

  Parameter<double> min_x_{this, "min_x", -2.4, {-10, -1}, "left end of the track (m); leaving it ends the episode"};
  Parameter<double> max_x_{this, "max_x", 2.4, {1, 10}, "right end of the track (m); leaving it ends the episode"};
  Parameter<double> reward_area_radius_{this, "reward_area_radius", 2.4, {0.1, 10},
                                        "|x| (m) inside which the pole's height cos θ is paid, else -1"};
  Parameter<double> boundry_penalty_{this, "boundry_penalty", 100, {0, 1000},
                                     "penalty for leaving the track (dotRL's spelling, boundryPenalty)"};
  Parameter<double> discount_factor_{this, "discount_factor", 0.9, {0, 1}, "discount factor",
                                     Changeable::kBeforeStart};
  Parameter<double> g_{this, "g", 9.81, {0, {}}, "gravity (m/s²)"};
  Parameter<double> m_c_{this, "m_c", 1, {0, {}}, "cart mass (kg)"};
  Parameter<double> m_p_{this, "m_p", 0.1, {1e-6, {}}, "pole mass (kg; > 0: the pole friction divides by it)"};
  Parameter<double> l_{this, "l", 0.5, {1e-6, {}}, "half the pole's length (m; > 0)"};
  Parameter<double> mic_{this, "mic", 0.0005, {0, {}}, "cart-track Coulomb friction coefficient"};
  Parameter<double> mip_{this, "mip", 0.000002, {0, {}}, "pole-cart viscous friction coefficient"};
  Choice<Integrator> integrator_{this,
                                 "integrator",
                                 Integrator::kRk4,
                                 {{"rk4", Integrator::kRk4}, {"dotrl", Integrator::kDotRL}},
                                 "rk4: Runge-Kutta 4 (rk4_steps per 0.1 s); dotrl: dotRL's 0.01 s Taylor steps "
                                 "(golden traces)",
                                 Changeable::kBeforeStart};
  Parameter<int> rk4_steps_{this, "rk4_steps", 2, {1, 1000}, "Runge-Kutta 4 steps per 0.1 s control interval"};

  Vector state_ = Vector::Zero();
  double theta_ = 0;  // the angle itself, kept only by the dotrl integrator (it sums θ as dotRL did)
  double reward_ = 0;
};

}  // namespace rlbridge
