#include "environments/classic_cart_pole.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "core/registry.h"

namespace rlbridge {

using classic_control::Float32;

CartPoleV1::CartPoleV1() {
  MutableReported().Publish("x", "the cart's position (m)", &x_);
  MutableReported().Publish("theta", "the pole's angle from upright (rad)", &theta_);
  Observe();
}

EnvironmentDescription<double, int> CartPoleV1::Description() const {
  // Gymnasium's Box(-high, high, float32) with high = [2·2.4, inf, 2·θ_threshold, inf].
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const double x_bound = Float32(kXThreshold * 2), theta_bound = Float32(kThetaThreshold * 2);
  EnvironmentDescription<double, int> description;
  description.state.dimensions = {{.min = -x_bound, .max = x_bound, .average = 0.0},
                                  {.min = -kInf, .max = kInf, .average = 0.0},
                                  {.min = -theta_bound, .max = theta_bound, .average = 0.0},
                                  {.min = -kInf, .max = kInf, .average = 0.0}};
  description.action.dimensions = {{.min = 0, .max = 1}};
  description.reward = sutton_barto_reward_ ? DimensionDescription<double>{.min = -1.0, .max = 0.0}
                                            : DimensionDescription<double>{.min = 0.0, .max = 1.0};
  description.discount = discount_factor_;
  return description;
}

void CartPoleV1::ParametersChanged() {
  if (gymnasium_seed_ >= 0 && gymnasium_seed_ != applied_seed_) SeedLikeGymnasium(gymnasium_seed_.Get());
  applied_seed_ = gymnasium_seed_;
}

void CartPoleV1::StartEpisode() {
  // Generator.uniform(-0.05, 0.05, size=(4,)): one draw per value, in order.
  double state[4];
  for (double& value : state) value = start_.Uniform(BoundRng(), -kStartBound, kStartBound);
  SetState(state);
}

void CartPoleV1::SetState(std::span<const double> state) {
  if (state.size() != 4)
    throw std::invalid_argument("CartPole-v1: a state is [x, x_dot, theta, theta_dot], 4 values; got " +
                                std::to_string(state.size()));
  x_ = state[0];
  x_dot_ = state[1];
  theta_ = state[2];
  theta_dot_ = state[3];
  terminated_before_ = false;
  Observe();
  current_state_.SetTerminal(false);  // Gymnasium's reset never reports termination
}

double CartPoleV1::PerformAction(const Action<int>& action) {
  const int a = action.SingleValue();
  if (a != 0 && a != 1)
    throw std::invalid_argument("CartPole-v1: action " + std::to_string(a) + " is neither 0 (push left) nor 1 (push right)");
  // cartpole.py's step, operation for operation (np.square(v) is v * v).
  const double force = a == 1 ? kForce : -kForce;
  const double costheta = std::cos(theta_), sintheta = std::sin(theta_);
  const double temp = (force + kPoleMassLength * (theta_dot_ * theta_dot_) * sintheta) / kTotalMass;
  const double thetaacc = (kGravity * sintheta - costheta * temp) /
                          (kHalfLength * (4.0 / 3.0 - kMassPole * (costheta * costheta) / kTotalMass));
  const double xacc = temp - kPoleMassLength * thetaacc * costheta / kTotalMass;
  x_ = x_ + kTau * x_dot_;
  x_dot_ = x_dot_ + kTau * xacc;
  theta_ = theta_ + kTau * theta_dot_;
  theta_dot_ = theta_dot_ + kTau * thetaacc;
  Observe();
  const bool sutton_barto = sutton_barto_reward_;
  if (!current_state_.IsTerminal()) return sutton_barto ? 0.0 : 1.0;
  if (!terminated_before_) {
    terminated_before_ = true;
    return sutton_barto ? -1.0 : 1.0;
  }
  return sutton_barto ? -1.0 : 0.0;  // stepping past the end, as Gymnasium rewards it
}

void CartPoleV1::Observe() {
  current_state_.Resize(4);
  current_state_[0] = Float32(x_);
  current_state_[1] = Float32(x_dot_);
  current_state_[2] = Float32(theta_);
  current_state_[3] = Float32(theta_dot_);
  current_state_.SetTerminal(x_ < -kXThreshold || x_ > kXThreshold || theta_ < -kThetaThreshold ||
                             theta_ > kThetaThreshold);
}

}  // namespace rlbridge

RLBRIDGE_REGISTER_ENVIRONMENT(rlbridge::CartPoleV1, "CartPole-v1",
                              "balance a pole on a cart, Gymnasium's CartPole-v1 bit for bit");
