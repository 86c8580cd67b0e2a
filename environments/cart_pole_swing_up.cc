#include "environments/cart_pole_swing_up.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "core/registry.h"
#include "environments/numerics/rk4.h"

namespace rlbridge {

namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;
enum Index { kX, kXDot, kSin, kCos, kThetaDot };

// dotRL's NonZeroSignum (§3.3): +1 for 0, so a cart at rest feels friction as if moving right.
double NonZeroSignum(double v) { return v < 0 ? -1.0 : 1.0; }

}  // namespace

CartPoleSwingUp::CartPoleSwingUp() {
  MutableReported().Publish("pole_angle", "pole angle θ (rad, 0 upright, π hanging, in [0, 2π))",
                            [this]() -> std::optional<double> { return PoleAngle(); });
  MutableReported().Publish("cart_position", "cart position x (m)",
                            [this]() -> std::optional<double> { return state_[kX]; });
  StartEpisodeAt(0, 0, std::numbers::pi, 0);
}

EnvironmentDescription<double, int> CartPoleSwingUp::Description() const {
  EnvironmentDescription<double, int> description;
  // dotRL's bounds, averages and standard deviations (§4.1). The velocity bounds are dotRL's too;
  // with the default masses the long-run test sees |x'| < 10 and |θ'| < 20.
  description.state.dimensions = {
      {.min = min_x_.Get(), .max = max_x_.Get(), .average = 0.0, .standard_deviation = 2.0},
      {.min = -100.0, .max = 100.0, .average = 0.0, .standard_deviation = 3.0},
      {.min = -1.0, .max = 1.0, .average = 0.0, .standard_deviation = 0.8},
      {.min = -1.0, .max = 1.0, .average = 0.0, .standard_deviation = 0.8},
      {.min = -100.0, .max = 100.0, .average = 0.0, .standard_deviation = 4.0},
  };
  description.action.dimensions = {{.min = 0, .max = 3}};
  description.reward = {.min = std::min(-1.0, -boundry_penalty_.Get()), .max = 1.0};
  description.discount = discount_factor_;
  return description;
}

// The dotrl integrator sums θ itself; after a switch to it, θ is taken from the circle.
void CartPoleSwingUp::ParametersChanged() { theta_ = AngleOnCircle(); }

void CartPoleSwingUp::StartEpisode() { StartEpisodeAt(0, 0, std::numbers::pi, 0); }

void CartPoleSwingUp::StartEpisodeAt(double x, double x_dot, double theta, double theta_dot) {
  theta_ = theta;
  state_ << x, x_dot, std::sin(theta), std::cos(theta), theta_dot;
  reward_ = 0;
  Observe();
}

double CartPoleSwingUp::PoleAngle() const { return integrator_ == Integrator::kDotRL ? theta_ : AngleOnCircle(); }

double CartPoleSwingUp::AngleOnCircle() const {
  const double theta = std::atan2(state_[kSin], state_[kCos]);
  return theta < 0 ? theta + kTwoPi : theta;
}

double CartPoleSwingUp::Energy() const {
  const double m = m_p_, l = l_, x_dot = state_[kXDot], theta_dot = state_[kThetaDot];
  return 0.5 * (m_c_ + m) * x_dot * x_dot + m * l * x_dot * theta_dot * state_[kCos] +
         2.0 / 3.0 * m * l * l * theta_dot * theta_dot + m * g_ * l * state_[kCos];
}

CartPoleSwingUp::Coefficients CartPoleSwingUp::MakeCoefficients(double force) const {
  const double m = m_p_, l = l_, inverse_mass = 1 / (m_c_ + m);
  return {.force = force,
          .g = g_,
          .mic = mic_,
          .inverse_mass = inverse_mass,
          .ml = m * l,
          .mip_over_ml = mip_ / (m * l),
          .four_thirds_l = 4.0 / 3.0 * l,
          .ml_over_mass = m * l * inverse_mass};
}

// Florian's eqs. (21) and (22), the same as COMPONENTS.md §4.1's with the constants gathered, so an
// evaluation divides once.
CartPoleSwingUp::Vector CartPoleSwingUp::Derivative(const Vector& y, const Coefficients& k) {
  const double s = y[kSin], c = y[kCos], theta_dot = y[kThetaDot];
  const double friction = k.mic * NonZeroSignum(y[kXDot]);
  const double theta_acc =
      (k.g * s + c * (-k.force - k.ml * theta_dot * theta_dot * s + friction) * k.inverse_mass -
       k.mip_over_ml * theta_dot) /
      (k.four_thirds_l - k.ml_over_mass * c * c);
  const double x_acc = (k.force + k.ml * (theta_dot * theta_dot * s - theta_acc * c) - friction) * k.inverse_mass;
  Vector derivative;
  derivative << y[kXDot], x_acc, c * theta_dot, -s * theta_dot, theta_acc;
  return derivative;
}

void CartPoleSwingUp::StepDotRL(const Coefficients& k) {
  double& x = state_[kX];
  double& x_dot = state_[kXDot];
  double& theta_dot = state_[kThetaDot];
  for (double t = 0; t < kControlInterval; t += kDotRLSubstep) {
    const double dt = std::min(kDotRLSubstep, kControlInterval - t);
    const Vector derivative = Derivative(state_, k);
    const double x_acc = derivative[kXDot], theta_acc = derivative[kThetaDot];
    x += x_dot * dt + 0.5 * x_acc * dt * dt;
    x_dot += x_acc * dt;
    theta_ += theta_dot * dt + 0.5 * theta_acc * dt * dt;
    theta_dot += theta_acc * dt;
    if (theta_ < 0) theta_ += kTwoPi;
    if (theta_ > kTwoPi) theta_ -= kTwoPi;
    state_[kSin] = std::sin(theta_);
    state_[kCos] = std::cos(theta_);
  }
}

double CartPoleSwingUp::PerformAction(const Action<int>& action) {
  const int a = action.SingleValue();
  if (a < 0 || a > 3)
    throw std::invalid_argument("cart-pole-swing-up: action " + std::to_string(a) +
                                " is outside 0..3 (forces -5, -0.1, +0.1, +5 N)");
  const Coefficients k = MakeCoefficients(kForces[a]);
  if (integrator_ == Integrator::kDotRL) {
    StepDotRL(k);
  } else {
    const double h = kControlInterval / rk4_steps_;
    const auto derivative = [&k](const Vector& y) { return Derivative(y, k); };
    for (int i = 0; i < rk4_steps_; ++i) state_ = numerics::Rk4Step(derivative, state_, h);
    // Back onto the unit circle: RK4 keeps sin² + cos² = 1 only to its truncation error.
    const double norm = std::sqrt(state_[kSin] * state_[kSin] + state_[kCos] * state_[kCos]);
    state_[kSin] /= norm;
    state_[kCos] /= norm;
  }
  const double x = state_[kX];
  if (x < min_x_ || x > max_x_)
    reward_ = -boundry_penalty_;
  else if (std::abs(state_[kThetaDot]) < kRewardSpinLimit && std::abs(x) < reward_area_radius_)
    reward_ = state_[kCos];
  else
    reward_ = -1;
  Observe();
  return reward_;
}

void CartPoleSwingUp::Observe() {
  current_state_.Resize(kStateDimensions);
  std::copy(state_.data(), state_.data() + kStateDimensions, current_state_.Values().begin());
  current_state_.SetTerminal(state_[kX] < min_x_ || state_[kX] > max_x_);
}

}  // namespace rlbridge

RLBRIDGE_REGISTER_ENVIRONMENT(rlbridge::CartPoleSwingUp, "cart-pole-swing-up",
                              "swing a pole up from hanging and balance it on a cart (dotRL CartPoleSwingUp)");
