#include "environments/mountain_car.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/registry.h"

namespace rlbridge {

MountainCar::MountainCar() {
  MutableReported().Publish("position", "the car's position", &position_);
  MutableReported().Publish("velocity", "the car's velocity (per step)", &velocity_);
  MutableReported().Publish("max_position", "the rightmost position reached in this episode", &max_position_reached_);
  // Before the first StartEpisode the car stands at (0, 0), as dotRL's did.
  Observe();
}

EnvironmentDescription<double, int> MountainCar::Description() const {
  EnvironmentDescription<double, int> description;
  const double min_p = min_position_, max_p = max_position_, min_v = min_velocity_, max_v = max_velocity_;
  description.state.dimensions.push_back(
      {.min = min_p, .max = max_p, .average = (min_p + max_p) / 2, .standard_deviation = 0.1});
  if (observation_ == Observation::kVelocity) {
    description.state.dimensions.push_back(
        {.min = min_v, .max = max_v, .average = (min_v + max_v) / 2, .standard_deviation = 0.1});
  } else {
    // v² of a v spread evenly over ±bound: mean bound²/3, deviation bound²·2/√45.
    const double bound = std::max(min_v * min_v, max_v * max_v);
    description.state.dimensions.push_back(
        {.min = 0.0, .max = bound, .average = bound / 3, .standard_deviation = bound * 2 / std::sqrt(45.0)});
  }
  description.action.dimensions = {{.min = 0, .max = 2}};
  description.reward = {.min = std::min(reward_per_step_.Get(), reward_at_goal_.Get()),
                        .max = std::max(reward_per_step_.Get(), reward_at_goal_.Get())};
  description.discount = discount_factor_;
  return description;
}

void MountainCar::StartEpisode() {
  const double position = initial_position_ + kStartPositionSpread * (rng().NextDouble() - 0.5);
  const double velocity = initial_velocity_ + kStartVelocitySpread * (rng().NextDouble() - 0.5);
  PlaceAt(position, velocity);
}

void MountainCar::PlaceAt(double position, double velocity) {
  position_ = position;
  velocity_ = velocity;
  max_position_reached_ = position;
  if (start_observation_ == StartObservation::kFresh)
    Observe();
  else
    current_state_.SetTerminal(false);  // stale values, but an episode that can run
}

void MountainCar::ParametersChanged() {
  if (min_position_ >= max_position_ || min_velocity_ > max_velocity_)
    throw ParameterError("mountain-car: min_position must be below max_position and min_velocity at most "
                         "max_velocity (have [" + min_position_.ValueText() + ", " + max_position_.ValueText() +
                         "] and [" + min_velocity_.ValueText() + ", " + max_velocity_.ValueText() + "])");
}

double MountainCar::PerformAction(const Action<int>& action) {
  const int a = action.SingleValue();
  if (a < 0 || a > 2)
    throw std::invalid_argument("mountain-car: action " + std::to_string(a) +
                                " is outside 0..2 (0 reverse, 1 coast, 2 forward)");
  // Sutton & Barto's update (§4.4): throttle and slope change the velocity, the velocity the position.
  velocity_ += (a - 1) * acceleration_factor_ + std::cos(hill_peak_frequency_ * position_) * gravity_factor_;
  velocity_ = std::clamp(velocity_, min_velocity_.Get(), max_velocity_.Get());
  position_ = std::clamp(position_ + velocity_, min_position_.Get(), max_position_.Get());
  if (position_ == min_position_ && velocity_ < 0) velocity_ = 0;  // an inelastic left wall
  max_position_reached_ = std::max(max_position_reached_, position_);
  Observe();
  return current_state_.IsTerminal() ? reward_at_goal_ : reward_per_step_;
}

void MountainCar::Observe() {
  current_state_.Resize(2);
  current_state_[0] = position_;
  current_state_[1] = observation_ == Observation::kVelocity ? velocity_ : velocity_ * velocity_;
  current_state_.SetTerminal(position_ >= goal_position_);
}

}  // namespace rlbridge

RLBRIDGE_REGISTER_ENVIRONMENT(rlbridge::MountainCar, "mountain-car",
                              "drive an underpowered car up a hill by rocking (dotRL MountainCar)");
