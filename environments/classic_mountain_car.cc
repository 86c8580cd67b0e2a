#include "environments/classic_mountain_car.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/registry.h"

namespace rlbridge {

using classic_control::Float32;

MountainCarV0::MountainCarV0() {
  MutableReported().Publish("position", "the car's position", &position_);
  MutableReported().Publish("velocity", "the car's velocity (per step)", &velocity_);
  Observe();
}

EnvironmentDescription<double, int> MountainCarV0::Description() const {
  EnvironmentDescription<double, int> description;
  description.state.dimensions = {{.min = Float32(kMinPosition), .max = Float32(kMaxPosition)},
                                  {.min = Float32(-kMaxSpeed), .max = Float32(kMaxSpeed), .average = 0.0}};
  description.action.dimensions = {{.min = 0, .max = 2}};
  description.reward = {.min = -1.0, .max = -1.0};
  description.discount = discount_factor_;
  return description;
}

void MountainCarV0::ParametersChanged() {
  if (gymnasium_seed_ >= 0 && gymnasium_seed_ != applied_seed_) SeedLikeGymnasium(gymnasium_seed_.Get());
  applied_seed_ = gymnasium_seed_;
}

void MountainCarV0::StartEpisode() {
  const double state[2] = {start_.Uniform(BoundRng(), kStartLow, kStartHigh), 0.0};
  SetState(state);
}

void MountainCarV0::SetState(std::span<const double> state) {
  if (state.size() != 2)
    throw std::invalid_argument("MountainCar-v0: a state is [position, velocity], 2 values; got " +
                                std::to_string(state.size()));
  position_ = state[0];
  velocity_ = state[1];
  Observe();
  current_state_.SetTerminal(false);  // Gymnasium's reset never reports termination
}

double MountainCarV0::PerformAction(const Action<int>& action) {
  const int a = action.SingleValue();
  if (a < 0 || a > 2)
    throw std::invalid_argument("MountainCar-v0: action " + std::to_string(a) +
                                " is outside 0..2 (0 push left, 1 coast, 2 push right)");
  // mountain_car.py's step, operation for operation (np.clip is min(max(·))).
  velocity_ = velocity_ + ((a - 1) * kForce + std::cos(3 * position_) * (-kGravity));
  velocity_ = std::min(std::max(velocity_, -kMaxSpeed), kMaxSpeed);
  position_ = position_ + velocity_;
  position_ = std::min(std::max(position_, kMinPosition), kMaxPosition);
  if (position_ == kMinPosition && velocity_ < 0) velocity_ = 0;  // an inelastic left wall
  Observe();
  return -1.0;
}

void MountainCarV0::Observe() {
  current_state_.Resize(2);
  current_state_[0] = Float32(position_);
  current_state_[1] = Float32(velocity_);
  current_state_.SetTerminal(position_ >= kGoalPosition && velocity_ >= goal_velocity_);
}

}  // namespace rlbridge

RLBRIDGE_REGISTER_ENVIRONMENT(rlbridge::MountainCarV0, "MountainCar-v0",
                              "rock a car up a hill, Gymnasium's MountainCar-v0 bit for bit");
