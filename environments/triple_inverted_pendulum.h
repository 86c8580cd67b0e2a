// Triple inverted pendulum on a cart (dotRL TripleInvertedPendulum, COMPONENTS.md §4.10): three
// links in a chain on a cart driven by a force command; keep them upright and the cart centred. The
// constants look like the identified parameters of a laboratory rig; the equations of motion are
// the Lagrangian ones, B(q) q'' = f - h(q) - C(q, q') q', with q = [x, th1, th2, th3].
//
//   state        [x, th1, th2, th3, x', th1', th2', th3']: metres, radians from vertical-up
//                (absolute, not relative to the previous link), and their rates
//   action       a force command u, clipped to [min_f, max_f]; the cart feels ks * u newtons
//   step         external_discretization seconds in substeps of internal_discretization:
//                q += dt q' + dt^2 q'' / 2, q' += dt q'' (dotRL's scheme), angles then wrapped once
//                into (-pi, pi]
//   reward       -force_penalty * |u - clipped u|, then -(|x| + |th1| + |th2| + |th3|) while the
//                cart is in [min_x, max_x] and every |th_i| <= 20 degrees, else -boundary_penalty
//                and the episode ends
//   start        all zero but th3 = 0.001 (deterministic); discount 0.9
//
// §8 quirks, decided (`compatibility` = "dotrl" restores all three for dotRL's traces):
// * #9 C(3,2) multiplied its viscous term -c2 instead of adding it: the Coriolis term of the second
//   link's equation then vanishes with the joint friction, so even a frictionless pendulum gains or
//   loses energy. Added here, as in every other row.
// * #10 the Coulomb friction took the sign of the positions (a pull towards 0, not friction); here
//   it opposes each coordinate's velocity, so it only ever dissipates energy.
// * #11 the link-1 inertia term a10 used m2 where the kinetic energy has m1 (l1 is link 1's centre
//   of mass); m1 here.
// * #12 dotRL described the action as +-10 but clipped at +-30 (min_f, max_f): the description is
//   [min_f, max_f] here. Actions that are NaN or infinite are refused with an error.
// Bounds: dotRL gives only averages and deviations (kept). The position and angle bounds are the box
// outside which the episode ends (a terminal state lies just outside it); the rates get bounds no
// run of actions in [-30, 30] was seen to approach (kMaxCartSpeed, kMaxAngularSpeed; the tests drive
// it hard), and leaving them also ends the episode, so every state an agent acts in is inside.
// `friction` = false removes all friction (for checking that the dynamics conserve energy).
#pragma once

#include <Eigen/Dense>

#include "core/component.h"

namespace rlbridge {

class TripleInvertedPendulum final : public Environment<double, double> {
 public:
  static constexpr double kGravity = 9.8;                                     // m/s^2
  static constexpr double kCartMass = 1.014;                                  // kg
  static constexpr double kMass1 = 0.4506, kMass2 = 0.219, kMass3 = 0.0568;   // kg
  static constexpr double kCentre1 = 0.37, kCentre2 = 0.3, kCentre3 = 0.05;   // joint to centre of mass, m
  static constexpr double kLength1 = 0.43, kLength2 = 0.33, kLength3 = 0.13;  // joint to joint, m
  static constexpr double kInertia1 = 0.0042, kInertia2 = 0.0012, kInertia3 = 0.00010609;  // kg m^2
  static constexpr double kCartViscous = 5.5;                                 // N s/m
  static constexpr double kJointViscous = 0.00026875;                         // N m s, each joint
  static constexpr double kForceGain = 24.7125;                               // N per unit of command
  static constexpr double kCartCoulomb = 0.07, kJointCoulomb = 0.003;         // friction coefficients
  static constexpr double kCoulombFactor[4] = {1.3, 0.506, 0.219, 0.568};     // dotRL's a37..a40
  static constexpr double kMaxAngle = 20 * 3.14159265358979323846 / 180;      // rad: the box
  static constexpr double kStartAngle3 = 0.001;                               // rad
  static constexpr double kMaxCartSpeed = 60;                                 // m/s
  static constexpr double kMaxAngularSpeed = 120;                             // rad/s
  static constexpr double kDiscount = 0.9;

  enum class Compatibility { kFixed, kDotRL };
  using Vector4 = Eigen::Matrix<double, 4, 1>;

  TripleInvertedPendulum();
  EnvironmentDescription<double, double> Description() const override;
  void StartEpisode() override;
  double PerformAction(const Action<double>& action) override;
  void ParametersChanged() override;

  // Puts the system at a chosen state, for tests and evaluation.
  void PlaceAt(const Vector4& q, const Vector4& rates);
  const Vector4& Positions() const { return q_; }
  const Vector4& Rates() const { return dq_; }
  // Kinetic plus potential energy (J), with the potential zero when all links hang level.
  double Energy() const;

 private:
  // The coefficients a1..a36 of COMPONENTS.md §4.10 that the mode and `friction` choose.
  struct Coefficients {
    double link1_inertia;                      // a10
    double cart_viscous, viscous1, viscous2, viscous3;
    double cart_coulomb, coulomb1, coulomb2, coulomb3;
  };
  void ComputeCoefficients();
  Eigen::Matrix4d MassMatrix(const Vector4& q) const;
  Vector4 Accelerations(const Vector4& q, const Vector4& dq, double force) const;
  bool InsideBox() const;
  void Observe();

  Parameter<double> min_x_{this, "min_x", -1, {-1000, 0}, "left end of the track (m)", Changeable::kBeforeStart};
  Parameter<double> max_x_{this, "max_x", 1, {0, 1000}, "right end of the track (m)", Changeable::kBeforeStart};
  Parameter<double> min_f_{this, "min_f", -30, {-1000, 0}, "smallest force command", Changeable::kBeforeStart};
  Parameter<double> max_f_{this, "max_f", 30, {0, 1000}, "largest force command", Changeable::kBeforeStart};
  Parameter<double> force_penalty_{this, "force_penalty", 0.2, {0, 1e4},
                                   "penalty per unit a command is outside [min_f, max_f]"};
  Parameter<double> boundary_penalty_{this, "boundary_penalty", 100, {0, 1e4},
                                      "penalty for leaving the track or tilting a link past 20 degrees",
                                      Changeable::kBeforeStart};
  Parameter<double> internal_discretization_{this, "internal_discretization", 0.001, {0.001, 0.5},
                                             "integration substep (s)"};
  Parameter<double> external_discretization_{this, "external_discretization", 0.005, {0.001, 0.5},
                                             "time between actions (s)"};
  Parameter<bool> friction_{this, "friction", true, "viscous and Coulomb friction on the cart and the joints"};
  Choice<Compatibility> compatibility_{this,
                                       "compatibility",
                                       Compatibility::kFixed,
                                       {{"fixed", Compatibility::kFixed}, {"dotrl", Compatibility::kDotRL}},
                                       "fixed: the Lagrangian equations; dotrl: dotRL's three slips in them "
                                       "(§8 #9, #10, #11), for its traces"};

  Coefficients k_{};
  Vector4 q_ = Vector4::Zero(), dq_ = Vector4::Zero();
  double force_ = 0;  // the clipped command of the last step
};

}  // namespace rlbridge
