#include "environments/triple_inverted_pendulum.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "core/registry.h"

namespace rlbridge {

namespace {

using P = TripleInvertedPendulum;

// The coefficients of COMPONENTS.md §4.10 that depend on nothing but the rig's constants.
constexpr double a1 = P::kCartMass + P::kMass1 + P::kMass2 + P::kMass3;                     // total mass
constexpr double a2 = P::kMass1 * P::kCentre1 + (P::kMass2 + P::kMass3) * P::kLength1;      // = a9
constexpr double a3 = P::kMass2 * P::kCentre2 + P::kMass3 * P::kLength2;                    // = a18
constexpr double a4 = P::kMass3 * P::kCentre3;                                              // = a28
constexpr double a11 = a3 * P::kLength1;                                                    // = a14, a19, -a22
constexpr double a12 = P::kMass3 * P::kCentre3 * P::kLength1;                               // = a16, a29, -a33
constexpr double a20 = P::kInertia2 + P::kMass3 * P::kLength2 * P::kLength2 + P::kMass2 * P::kCentre2 * P::kCentre2;
constexpr double a21 = P::kMass3 * P::kCentre3 * P::kLength2;                               // = a25, a30, -a35
constexpr double a31 = P::kInertia3 + P::kMass3 * P::kCentre3 * P::kCentre3;
constexpr double a17 = -P::kGravity * (P::kMass1 * P::kCentre1 + P::kMass2 * P::kLength1 + P::kMass3 * P::kLength1);
constexpr double a27 = -P::kGravity * a3;
constexpr double a34 = -P::kGravity * P::kMass3 * P::kCentre3;

double Sign(double v) { return v > 0 ? 1.0 : v < 0 ? -1.0 : 0.0; }

// The angles' cosines and sines; those of the differences by the addition formulas (three sincos
// instead of twelve calls, equal to a few ulp).
struct Trig {
  double c1, c2, c3, s1, s2, s3, c12, c13, c23, s12, s13, s23;
  explicit Trig(const P::Vector4& q)
      : c1(std::cos(q[1])), c2(std::cos(q[2])), c3(std::cos(q[3])),
        s1(std::sin(q[1])), s2(std::sin(q[2])), s3(std::sin(q[3])),
        c12(c1 * c2 + s1 * s2), c13(c1 * c3 + s1 * s3), c23(c2 * c3 + s2 * s3),
        s12(s1 * c2 - c1 * s2), s13(s1 * c3 - c1 * s3), s23(s2 * c3 - c2 * s3) {}
};

Eigen::Matrix4d MassMatrixOf(const Trig& t, double link1_inertia) {
  Eigen::Matrix4d b;
  b << a1, a2 * t.c1, a3 * t.c2, a4 * t.c3,                //
      a2 * t.c1, link1_inertia, a11 * t.c12, a12 * t.c13,  //
      a3 * t.c2, a11 * t.c12, a20, a21 * t.c23,            //
      a4 * t.c3, a12 * t.c13, a21 * t.c23, a31;
  return b;
}

}  // namespace

TripleInvertedPendulum::TripleInvertedPendulum() {
  MutableReported().Publish("angle1_deg", "lower link's angle from vertical (degrees)",
                            [this]() -> std::optional<double> { return q_[1] * 180 / std::numbers::pi; });
  MutableReported().Publish("angle2_deg", "middle link's angle from vertical (degrees)",
                            [this]() -> std::optional<double> { return q_[2] * 180 / std::numbers::pi; });
  MutableReported().Publish("angle3_deg", "upper link's angle from vertical (degrees)",
                            [this]() -> std::optional<double> { return q_[3] * 180 / std::numbers::pi; });
  MutableReported().Publish("cart_position", "cart position (m)", [this]() -> std::optional<double> { return q_[0]; });
  MutableReported().Publish("force", "the clipped force command of the last step", &force_);
  ComputeCoefficients();
  q_[3] = kStartAngle3;
  Observe();
}

void TripleInvertedPendulum::ParametersChanged() { ComputeCoefficients(); }

void TripleInvertedPendulum::ComputeCoefficients() {
  const bool dotrl = compatibility_ == Compatibility::kDotRL;
  const double on = friction_ ? 1.0 : 0.0;
  // a10: the inertia of link 1 about its joint, i1 + m1 l1^2 + (m2 + m3) L1^2 (dotRL: m2 l1^2, #11).
  k_.link1_inertia = kInertia1 + (dotrl ? kMass2 : kMass1) * kCentre1 * kCentre1 +
                     (kMass2 + kMass3) * kLength1 * kLength1;
  k_.cart_viscous = on * kCartViscous;
  k_.viscous1 = k_.viscous2 = k_.viscous3 = on * kJointViscous;
  k_.cart_coulomb = on * kCartCoulomb * kCoulombFactor[0];
  k_.coulomb1 = on * kJointCoulomb * kCoulombFactor[1];
  k_.coulomb2 = on * kJointCoulomb * kCoulombFactor[2];
  k_.coulomb3 = on * kJointCoulomb * kCoulombFactor[3];
}

Eigen::Matrix4d TripleInvertedPendulum::MassMatrix(const Vector4& q) const {
  return MassMatrixOf(Trig(q), k_.link1_inertia);
}

// B(q) q'' = f - h(q) - C(q, q') q' (COMPONENTS.md §4.10), solved by LU as dotRL did.
TripleInvertedPendulum::Vector4 TripleInvertedPendulum::Accelerations(const Vector4& q, const Vector4& dq,
                                                                       double force) const {
  const bool dotrl = compatibility_ == Compatibility::kDotRL;
  const Trig trig(q);
  const double s1 = trig.s1, s2 = trig.s2, s3 = trig.s3, s12 = trig.s12, s13 = trig.s13, s23 = trig.s23;
  const double c1 = k_.viscous1, c2 = k_.viscous2, c3 = k_.viscous3;
  Eigen::Matrix4d c;
  // Row 3's first-link term: Coriolis -a11 s12 th1' plus the joint's -c2 (dotRL multiplied them, #9).
  const double c32 = dotrl ? -a11 * s12 * dq[1] * -c2 : -a11 * s12 * dq[1] - c2;
  c << k_.cart_viscous, -a2 * s1 * dq[1], -a3 * s2 * dq[2], -a4 * s3 * dq[3],  //
      0, c1 + c2, a11 * s12 * dq[2] - c2, a12 * s13 * dq[3],                  //
      0, c32, c2 + c3, a21 * s23 * dq[3] - c3,                                 //
      0, -a12 * s13 * dq[1], -a21 * s23 * dq[2] - c3, c3;
  const Vector4 h(0, a17 * s1, a27 * s2, a34 * s3);
  // Coulomb friction opposes each coordinate's velocity (dotRL: its position's sign, #10).
  const Vector4& signs = dotrl ? q : dq;
  const Vector4 f(kForceGain * force - Sign(signs[0]) * k_.cart_coulomb, -Sign(signs[1]) * k_.coulomb1,
                  -Sign(signs[2]) * k_.coulomb2, -Sign(signs[3]) * k_.coulomb3);
  const Vector4 rhs = f - h - c * dq;
  return MassMatrixOf(trig, k_.link1_inertia).partialPivLu().solve(rhs);
}

double TripleInvertedPendulum::Energy() const {
  const double kinetic = 0.5 * dq_.dot(MassMatrix(q_) * dq_);
  const double potential = -(a17 * std::cos(q_[1]) + a27 * std::cos(q_[2]) + a34 * std::cos(q_[3]));
  return kinetic + potential;
}

EnvironmentDescription<double, double> TripleInvertedPendulum::Description() const {
  EnvironmentDescription<double, double> description;
  const double std_devs[8] = {2, 0.1, 0.1, 0.1, 1, 1, 1, 1};  // dotRL's
  description.state.dimensions.resize(8);
  for (int i = 0; i < 8; ++i) {
    auto& d = description.state.dimensions[i];
    d.average = 0;
    d.standard_deviation = std_devs[i];
    const double bound = i == 0 ? 0 : i < 4 ? kMaxAngle : i == 4 ? kMaxCartSpeed : kMaxAngularSpeed;
    d.min = i == 0 ? min_x_.Get() : -bound;
    d.max = i == 0 ? max_x_.Get() : bound;
  }
  description.action.dimensions = {{.min = min_f_.Get(), .max = max_f_.Get()}};
  // For actions inside [min_f, max_f]; a clipped one costs force_penalty per unit beyond that.
  const double worst_inside = std::max(-min_x_.Get(), max_x_.Get()) + 3 * kMaxAngle;
  description.reward = {.min = -std::max(worst_inside, boundary_penalty_.Get()), .max = 0.0};
  description.discount = kDiscount;
  return description;
}

void TripleInvertedPendulum::Observe() {
  current_state_.Resize(8);
  auto s = current_state_.Values();
  for (int i = 0; i < 4; ++i) s[i] = q_[i], s[4 + i] = dq_[i];
  current_state_.SetTerminal(!InsideBox());
}

bool TripleInvertedPendulum::InsideBox() const {
  if (!(q_[0] >= min_x_ && q_[0] <= max_x_)) return false;
  for (int i = 1; i < 4; ++i)
    if (!(std::abs(q_[i]) <= kMaxAngle)) return false;
  // A guard for the described rate bounds (see the header): runs of in-range actions stay far inside.
  if (!(std::abs(dq_[0]) <= kMaxCartSpeed)) return false;
  for (int i = 1; i < 4; ++i)
    if (!(std::abs(dq_[i]) <= kMaxAngularSpeed)) return false;
  return true;
}

void TripleInvertedPendulum::StartEpisode() {
  ComputeCoefficients();
  q_ = Vector4(0, 0, 0, kStartAngle3);
  dq_.setZero();
  force_ = 0;
  Observe();
}

void TripleInvertedPendulum::PlaceAt(const Vector4& q, const Vector4& rates) {
  q_ = q;
  dq_ = rates;
  Observe();
}

double TripleInvertedPendulum::PerformAction(const Action<double>& action) {
  const double command = action.SingleValue();
  if (!std::isfinite(command))
    throw std::runtime_error("triple-inverted-pendulum: force command " + std::to_string(command) +
                             " is not a finite number");
  force_ = std::clamp(command, min_f_.Get(), max_f_.Get());
  double reward = -force_penalty_ * std::abs(command - force_);
  // dotRL's loop: substeps of internal_discretization, the last one shortened to end on time.
  const double step = external_discretization_, substep = internal_discretization_;
  for (double t = 0; t < step; t += substep) {
    const double dt = std::min(substep, step - t);
    const Vector4 ddq = Accelerations(q_, dq_, force_);
    q_ += dt * dq_ + 0.5 * dt * dt * ddq;
    dq_ += dt * ddq;
  }
  for (int i = 1; i < 4; ++i) {
    if (q_[i] > std::numbers::pi) {
      q_[i] -= 2 * std::numbers::pi;
    } else if (q_[i] <= -std::numbers::pi) {
      q_[i] += 2 * std::numbers::pi;
    }
  }
  Observe();
  if (current_state_.IsTerminal()) return reward - boundary_penalty_;
  return reward - (std::abs(q_[0]) + std::abs(q_[1]) + std::abs(q_[2]) + std::abs(q_[3]));
}

}  // namespace rlbridge

RLBRIDGE_REGISTER_ENVIRONMENT(rlbridge::TripleInvertedPendulum, "triple-inverted-pendulum",
                              "balance three links in a chain on a cart with a force (dotRL TripleInvertedPendulum)");
