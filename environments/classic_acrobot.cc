#include "environments/classic_acrobot.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "core/registry.h"

namespace rlbridge {

using classic_control::Float32;
using classic_control::PythonPow;
constexpr double kPi = std::numbers::pi;

AcrobotV1::AcrobotV1() {
  MutableReported().Publish("theta1", "the first link's angle from hanging down (rad)", &state_[0]);
  MutableReported().Publish("theta2", "the second link's angle relative to the first (rad)", &state_[1]);
  Observe();
}

EnvironmentDescription<double, int> AcrobotV1::Description() const {
  EnvironmentDescription<double, int> description;
  const double v1 = Float32(kMaxVel1), v2 = Float32(kMaxVel2);
  for (int i = 0; i < 4; ++i) description.state.dimensions.push_back({.min = -1.0, .max = 1.0});
  description.state.dimensions.push_back({.min = -v1, .max = v1, .average = 0.0});
  description.state.dimensions.push_back({.min = -v2, .max = v2, .average = 0.0});
  description.action.dimensions = {{.min = 0, .max = 2}};
  description.reward = {.min = -1.0, .max = 0.0};
  description.discount = discount_factor_;
  return description;
}

void AcrobotV1::ParametersChanged() {
  if (gymnasium_seed_ >= 0 && gymnasium_seed_ != applied_seed_) SeedLikeGymnasium(gymnasium_seed_.Get());
  applied_seed_ = gymnasium_seed_;
}

void AcrobotV1::StartEpisode() {
  // Generator.uniform(-0.1, 0.1, size=(4,)).astype(np.float32)
  double state[4];
  for (double& value : state) value = Float32(start_.Uniform(BoundRng(), -kStartBound, kStartBound));
  SetState(state);
}

void AcrobotV1::SetState(std::span<const double> state) {
  if (state.size() != 4)
    throw std::invalid_argument("Acrobot-v1: a state is [theta1, theta2, dtheta1, dtheta2], 4 values; got " +
                                std::to_string(state.size()));
  std::copy(state.begin(), state.end(), state_.begin());
  Observe();
  current_state_.SetTerminal(false);  // Gymnasium's reset never reports termination
}

// acrobot.py's _dsdt, operation for operation (Python evaluates left to right, as C++ does here).
AcrobotV1::Augmented AcrobotV1::Derivative(const Augmented& s) const {
  constexpr double m1 = kLinkMass1, m2 = kLinkMass2, l1 = kLinkLength1, lc1 = kLinkComPos1, lc2 = kLinkComPos2;
  constexpr double I1 = kLinkMoi, I2 = kLinkMoi, g = kGravity;
  const double a = s[4], theta1 = s[0], theta2 = s[1], dtheta1 = s[2], dtheta2 = s[3];
  // lc1**2 and the like are squares of exact binary fractions, exact whichever way they are taken.
  const double d1 =
      m1 * (lc1 * lc1) + m2 * (l1 * l1 + lc2 * lc2 + 2 * l1 * lc2 * std::cos(theta2)) + I1 + I2;
  const double d2 = m2 * (lc2 * lc2 + l1 * lc2 * std::cos(theta2)) + I2;
  const double phi2 = m2 * lc2 * g * std::cos(theta1 + theta2 - kPi / 2.0);
  const double phi1 = -m2 * l1 * lc2 * PythonPow(dtheta2, 2) * std::sin(theta2) -
                      2 * m2 * l1 * lc2 * dtheta2 * dtheta1 * std::sin(theta2) +
                      (m1 * lc1 + m2 * l1) * g * std::cos(theta1 - kPi / 2) + phi2;
  const double denominator = m2 * (lc2 * lc2) + I2 - PythonPow(d2, 2) / d1;
  const double ddtheta2 =
      book_or_nips_ == Dynamics::kNips
          ? (a + d2 / d1 * phi1 - phi2) / denominator
          : (a + d2 / d1 * phi1 - m2 * l1 * lc2 * PythonPow(dtheta1, 2) * std::sin(theta2) - phi2) / denominator;
  const double ddtheta1 = -(d2 * ddtheta2 + phi1) / d1;
  return {dtheta1, dtheta2, ddtheta1, ddtheta2, 0.0};
}

double AcrobotV1::PerformAction(const Action<int>& action) {
  const int a = action.SingleValue();
  if (a < 0 || a > 2)
    throw std::invalid_argument("Acrobot-v1: action " + std::to_string(a) +
                                " is outside 0..2 (torque -1, 0, +1)");
  constexpr double kTorques[3] = {-1.0, 0.0, 1.0};
  const Augmented y0 = {state_[0], state_[1], state_[2], state_[3], kTorques[a]};
  // acrobot.py's rk4 over t = [0, dt]: one step, elementwise as NumPy computes it.
  constexpr double dt = kDt - 0, dt2 = dt / 2.0;
  auto shifted = [&y0](const Augmented& k, double h) {
    Augmented y;
    for (std::size_t i = 0; i < y.size(); ++i) y[i] = y0[i] + h * k[i];
    return y;
  };
  const Augmented k1 = Derivative(y0);
  const Augmented k2 = Derivative(shifted(k1, dt2));
  const Augmented k3 = Derivative(shifted(k2, dt2));
  const Augmented k4 = Derivative(shifted(k3, dt));
  Augmented next;
  for (std::size_t i = 0; i < 4; ++i) next[i] = y0[i] + dt / 6.0 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
  // wrap() and bound() of acrobot.py.
  constexpr double diff = kPi - -kPi;
  for (int i = 0; i < 2; ++i) {
    while (next[i] > kPi) next[i] = next[i] - diff;
    while (next[i] < -kPi) next[i] = next[i] + diff;
  }
  next[2] = std::min(std::max(next[2], -kMaxVel1), kMaxVel1);
  next[3] = std::min(std::max(next[3], -kMaxVel2), kMaxVel2);
  std::copy(next.begin(), next.begin() + 4, state_.begin());
  Observe();
  return current_state_.IsTerminal() ? 0.0 : -1.0;
}

void AcrobotV1::Observe() {
  current_state_.Resize(6);
  current_state_[0] = Float32(std::cos(state_[0]));
  current_state_[1] = Float32(std::sin(state_[0]));
  current_state_[2] = Float32(std::cos(state_[1]));
  current_state_[3] = Float32(std::sin(state_[1]));
  current_state_[4] = Float32(state_[2]);
  current_state_[5] = Float32(state_[3]);
  current_state_.SetTerminal(-std::cos(state_[0]) - std::cos(state_[1] + state_[0]) > 1.0);
}

}  // namespace rlbridge

RLBRIDGE_REGISTER_ENVIRONMENT(rlbridge::AcrobotV1, "Acrobot-v1",
                              "swing a two-link arm's tip up, Gymnasium's Acrobot-v1 bit for bit");
