#include "environments/acrobot.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "core/registry.h"
#include "environments/numerics/dense_solve.h"
#include "environments/numerics/rk4.h"

namespace rlbridge {

namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;
enum Index { kSin1, kCos1, kThetaDot1, kSin2, kCos2, kThetaDot2 };

double Wrapped(double theta) {
  while (theta < 0) theta += kTwoPi;
  while (theta > kTwoPi) theta -= kTwoPi;
  return theta;
}

double AngleOnCircle(double s, double c) {
  const double theta = std::atan2(s, c);
  return theta < 0 ? theta + kTwoPi : theta;
}

}  // namespace

Acrobot::Acrobot() {
  MutableReported().Publish("tip_height", "height (m) of the tip above the pivot", &tip_height_);
  // dotRL's constructor state: hanging at rest.
  PlaceAt(3 * std::numbers::pi / 2, 0, 0, 0);
}

EnvironmentDescription<double, int> Acrobot::Description() const {
  EnvironmentDescription<double, int> description;
  for (int joint = 0; joint < 2; ++joint) {
    description.state.dimensions.push_back({.min = -1.0, .max = 1.0, .average = 0.0, .standard_deviation = 0.8});
    description.state.dimensions.push_back({.min = -1.0, .max = 1.0, .average = 0.0, .standard_deviation = 0.8});
    description.state.dimensions.push_back({.average = 0.0, .standard_deviation = 5.0});
  }
  description.action.dimensions = {{.min = 0, .max = 1}};
  if (reward_ == Reward::kDotRL)
    description.reward = {.min = -10.0, .max = 10.0};
  else
    description.reward = {.max = l_x_ + l_y_};
  description.discount = discount_factor_;
  return description;
}

// The dotrl integrator sums the angles themselves; after a switch to it they come from the circle.
void Acrobot::ParametersChanged() {
  theta1_ = AngleOnCircle(state_[kSin1], state_[kCos1]);
  theta2_ = AngleOnCircle(state_[kSin2], state_[kCos2]);
}

void Acrobot::StartEpisode() {
  const double theta1 = kTwoPi * rng().NextDouble();
  const double theta2 = kTwoPi * rng().NextDouble();
  if (start_velocities_ == StartVelocities::kZero)
    PlaceAt(theta1, 0, theta2, 0);
  else
    PlaceAt(theta1, state_[kThetaDot1], theta2, state_[kThetaDot2]);
}

void Acrobot::PlaceAt(double theta1, double theta1_dot, double theta2, double theta2_dot) {
  theta1_ = theta1;
  theta2_ = theta2;
  state_ << std::sin(theta1), std::cos(theta1), theta1_dot, std::sin(theta2), std::cos(theta2), theta2_dot;
  Observe();
}

Acrobot::Coefficients Acrobot::MakeCoefficients(double torque) const {
  const double l1 = l_x_, lc1 = lc_x_, lc2 = lc_y_, m1 = m_x_, m2 = m_y_;
  return {.torque = torque,
          .d11 = m1 * lc1 * lc1 + m2 * (l1 * l1 + lc2 * lc2) + i_x_ + i_y_,
          .d22 = m2 * lc2 * lc2 + i_y_,
          .d12 = m2 * lc2 * lc2 + i_y_,
          .b = m2 * l1 * lc2,
          .gravity1 = (m1 * lc1 + m2 * l1) * g_,
          .gravity2 = m2 * lc2 * g_,
          .damping = damping_};
}

// D(θ2) θ'' = τ - c(θ, θ') - φ(θ, θ') (Spong 1995; COMPONENTS.md §4.2's d, c and φ).
Acrobot::Vector Acrobot::Derivative(const Vector& y, const Coefficients& k) {
  const double s1 = y[kSin1], c1 = y[kCos1], w1 = y[kThetaDot1];
  const double s2 = y[kSin2], c2 = y[kCos2], w2 = y[kThetaDot2];
  Eigen::Matrix2d mass;
  mass << k.d11 + 2 * k.b * c2, k.d12 + k.b * c2, k.d12 + k.b * c2, k.d22;
  const double bs2 = k.b * s2;
  const double cos12 = c1 * c2 - s1 * s2;
  const double phi2 = k.gravity2 * cos12 + k.damping * w2;
  const double phi1 = k.gravity1 * c1 + k.gravity2 * cos12 + k.damping * w1;
  const Eigen::Vector2d rhs{-(-bs2 * w2 * w2 - 2 * bs2 * w1 * w2) - phi1, k.torque - bs2 * w1 * w1 - phi2};
  const Eigen::Vector2d acceleration = numerics::Solve2x2(mass, rhs);
  Vector derivative;
  derivative << c1 * w1, -s1 * w1, acceleration[0], c2 * w2, -s2 * w2, acceleration[1];
  return derivative;
}

void Acrobot::StepDotRL(const Coefficients& k) {
  const double ext = external_discretization_;
  const int substeps = static_cast<int>(std::floor(ext / internal_discretization_)) + 1;
  const double dt = ext / substeps;
  for (int i = 0; i < substeps; ++i) {
    const Vector derivative = Derivative(state_, k);
    const double acc1 = derivative[kThetaDot1], acc2 = derivative[kThetaDot2];
    theta1_ += state_[kThetaDot1] * dt + 0.5 * acc1 * dt * dt;
    state_[kSin1] = std::sin(theta1_);
    state_[kCos1] = std::cos(theta1_);
    state_[kThetaDot1] += acc1 * dt;
    theta2_ += state_[kThetaDot2] * dt + 0.5 * acc2 * dt * dt;
    state_[kSin2] = std::sin(theta2_);
    state_[kCos2] = std::cos(theta2_);
    state_[kThetaDot2] += acc2 * dt;
  }
  theta1_ = Wrapped(theta1_);
  theta2_ = Wrapped(theta2_);
}

double Acrobot::PerformAction(const Action<int>& action) {
  const int a = action.SingleValue();
  if (a < 0 || a > 1)
    throw std::invalid_argument("acrobot: action " + std::to_string(a) + " is outside 0..1 (0: -force, 1: +force)");
  const Coefficients k = MakeCoefficients(a == 1 ? force_.Get() : -force_.Get());
  if (integrator_ == Integrator::kDotRL) {
    StepDotRL(k);
  } else {
    const double h = external_discretization_ / rk4_steps_;
    const auto derivative = [&k](const Vector& y) { return Derivative(y, k); };
    for (int i = 0; i < rk4_steps_; ++i) state_ = numerics::Rk4Step(derivative, state_, h);
    // Back onto the unit circles: RK4 keeps sin² + cos² = 1 only to its truncation error.
    for (int joint : {kSin1, kSin2}) {
      const double norm = std::sqrt(state_[joint] * state_[joint] + state_[joint + 1] * state_[joint + 1]);
      state_[joint] /= norm;
      state_[joint + 1] /= norm;
    }
  }
  Observe();
  const auto& s = state_;
  const double velocity_cost = kVelocityCost * (s[kThetaDot1] * s[kThetaDot1] + s[kThetaDot2] * s[kThetaDot2]);
  if (reward_ == Reward::kDotRL) {
    const double cos12 = s[kCos1] * s[kCos2] - s[kSin1] * s[kSin2];
    return -l_x_ * s[kCos1] - l_y_ * cos12 - velocity_cost;
  }
  return tip_height_ - velocity_cost;
}

double Acrobot::TipHeight() const {
  const auto& s = state_;
  return l_x_ * s[kSin1] + l_y_ * (s[kSin1] * s[kCos2] + s[kCos1] * s[kSin2]);
}

double Acrobot::Energy() const {
  const Coefficients k = MakeCoefficients(0);
  const auto& s = state_;
  const double c2 = s[kCos2], w1 = s[kThetaDot1], w2 = s[kThetaDot2];
  const double d11 = k.d11 + 2 * k.b * c2, d12 = k.d12 + k.b * c2;
  const double kinetic = 0.5 * (d11 * w1 * w1 + 2 * d12 * w1 * w2 + k.d22 * w2 * w2);
  const double sin12 = s[kSin1] * s[kCos2] + s[kCos1] * s[kSin2];
  return kinetic + k.gravity1 * s[kSin1] + k.gravity2 * sin12;
}

void Acrobot::Observe() {
  current_state_.Resize(kStateDimensions);
  std::copy(state_.data(), state_.data() + kStateDimensions, current_state_.Values().begin());
  current_state_.SetTerminal(false);  // the acrobot never ends an episode (§4.2)
  tip_height_ = TipHeight();
}

}  // namespace rlbridge

RLBRIDGE_REGISTER_ENVIRONMENT(rlbridge::Acrobot, "acrobot",
                              "swing up a two-link pendulum driven at the elbow only (dotRL Acrobot)");
