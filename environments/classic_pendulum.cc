#include "environments/classic_pendulum.h"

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

PendulumV1::PendulumV1() {
  MutableReported().Publish("theta", "the angle from upright (rad, unwrapped)", &theta_);
  MutableReported().Publish("theta_dot", "the angular velocity (rad/s)", &theta_dot_);
  Observe();
}

EnvironmentDescription<double, double> PendulumV1::Description() const {
  EnvironmentDescription<double, double> description;
  description.state.dimensions = {{.min = -1.0, .max = 1.0},
                                  {.min = -1.0, .max = 1.0},
                                  {.min = -kMaxSpeed, .max = kMaxSpeed, .average = 0.0}};
  description.action.dimensions = {{.min = -kMaxTorque, .max = kMaxTorque, .average = 0.0}};
  // The worst cost: θ = π, θ̇ = 8, u = 2.
  description.reward = {.min = -(kPi * kPi + 0.1 * kMaxSpeed * kMaxSpeed + 0.001 * kMaxTorque * kMaxTorque),
                        .max = 0.0};
  description.discount = discount_factor_;
  return description;
}

void PendulumV1::ParametersChanged() {
  if (gymnasium_seed_ >= 0 && gymnasium_seed_ != applied_seed_) SeedLikeGymnasium(gymnasium_seed_.Get());
  applied_seed_ = gymnasium_seed_;
}

void PendulumV1::StartEpisode() {
  // Generator.uniform(low=-high, high=high) with high = [π, 1]: one draw per element, in order.
  const double theta = start_.Uniform(BoundRng(), -kPi, kPi);
  const double state[2] = {theta, start_.Uniform(BoundRng(), -kStartVelocity, kStartVelocity)};
  SetState(state);
}

void PendulumV1::SetState(std::span<const double> state) {
  if (state.size() != 2)
    throw std::invalid_argument("Pendulum-v1: a state is [theta, theta_dot], 2 values; got " +
                                std::to_string(state.size()));
  theta_ = state[0];
  theta_dot_ = state[1];
  last_torque_ = 0;
  Observe();
}

double PendulumV1::PerformAction(const Action<double>& action) {
  // pendulum.py's step, operation for operation and type for type: u is np.float32, and NumPy 2
  // computes a Python float times np.float32 in float32 (NEP 50).
  const auto max_torque = static_cast<float>(kMaxTorque);
  const float u = std::min(std::max(static_cast<float>(action.SingleValue()), -max_torque), max_torque);
  last_torque_ = u;
  const double th = theta_, thdot = theta_dot_;
  // angle_normalize(th) = ((th + π) % (2π)) - π, with Python's remainder.
  const double normalized = classic_control::PythonRemainder(th + kPi, 2 * kPi) - kPi;
  const float torque_cost = 0.001f * classic_control::NumpyPowF(u, 2.0f);
  const double costs = PythonPow(normalized, 2) + 0.1 * PythonPow(thdot, 2) + torque_cost;
  const double g = g_;
  const float torque_term = static_cast<float>(3.0 / (kMass * (kLength * kLength))) * u;
  double newthdot = thdot + (3 * g / (2 * kLength) * std::sin(th) + torque_term) * kDt;
  newthdot = std::min(std::max(newthdot, -kMaxSpeed), kMaxSpeed);
  theta_ = th + newthdot * kDt;
  theta_dot_ = newthdot;
  Observe();
  return -costs;
}

void PendulumV1::Observe() {
  current_state_.Resize(3);
  current_state_[0] = Float32(std::cos(theta_));
  current_state_[1] = Float32(std::sin(theta_));
  current_state_[2] = Float32(theta_dot_);
  current_state_.SetTerminal(false);
}

}  // namespace rlbridge

RLBRIDGE_REGISTER_ENVIRONMENT(rlbridge::PendulumV1, "Pendulum-v1",
                              "swing a pendulum up and hold it, Gymnasium's Pendulum-v1 bit for bit");
