#include "environments/kimura_robot.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "core/registry.h"

namespace rlbridge {

namespace {

constexpr double kDegree = std::numbers::pi / 180;
constexpr double kShoulderX = KimurasRobot::kBodyLength, kShoulderY = KimurasRobot::kBodyHeight;

// dotRL's loop over one time unit: "t < 1, t += dt" with dt never shortened.
int SubstepCount(double dt) {
  int count = 0;
  for (double t = 0; t < 1; t += dt) ++count;
  return count;
}

}  // namespace

KimurasRobot::KimurasRobot() {
  MutableReported().Publish("distance", "forward distance of the body this episode (robot units)", &distance_);
  MutableReported().Publish("tip_on_ground", "1 while the arm's tip touches the ground",
                            [this]() -> std::optional<double> { return tip_on_ground_ ? 1.0 : 0.0; });
  // Before the first episode the observation is dotRL's constructor state [0, 0].
  current_state_ = State<double>{0, 0};
  RefreshTip();
}

EnvironmentDescription<double, int> KimurasRobot::Description() const {
  EnvironmentDescription<double, int> description;
  // Averages and deviations as dotRL gives them; the bounds are the joint limits.
  description.state.dimensions = {{.min = kMinArc0, .max = kMaxArc0, .average = 14, .standard_deviation = 19},
                                  {.min = kMinArc1, .max = kMaxArc1, .average = -55, .standard_deviation = 55}};
  description.action.dimensions = {{.min = 0, .max = kActionCount - 1}};
  // The last substep may run past the time unit, so a step lasts SubstepCount * dt.
  const double travel = kMaxTipSpeed * SubstepCount(internal_time_discretization_) * internal_time_discretization_;
  const double penalties = 2 * kNoise * unary_action_penalty_ + no_move_penalty_;
  description.reward = {.min = -travel - penalties, .max = travel};
  description.discount = discount_;
  return description;
}

void KimurasRobot::RefreshTip() {
  const double a0 = arc0_ * kDegree, a01 = (arc0_ + arc1_) * kDegree;
  const double tip_x = kShoulderX + kUpperArm * std::cos(a0) + kForearm * std::cos(a01);
  const double tip_y = kShoulderY + kUpperArm * std::sin(a0) + kForearm * std::sin(a01);
  tip_on_ground_ = tip_y < 0;
  // A tip below the ground tilts the body about its rear corner until the tip is on the ground;
  // the two contacts are then tip_reach_ apart (rotation keeps the distance).
  tip_reach_ = std::sqrt(tip_x * tip_x + tip_y * tip_y);
}

void KimurasRobot::Observe() {
  current_state_.Resize(2);
  current_state_[0] = arc0_;
  current_state_[1] = arc1_;
  current_state_.SetTerminal(false);
}

void KimurasRobot::StartEpisode() {
  arc0_ = kStartArc0;
  arc1_ = kStartArc1;
  distance_ = 0;
  RefreshTip();
  if (compatibility_ == Compatibility::kFixed) Observe();
}

double KimurasRobot::PerformAction(const Action<int>& action) {
  static constexpr double kTargets[kActionCount][2] = {{-1, -1}, {-1, 1}, {1, -1}, {1, 1}};
  const int a = action.SingleValue();
  if (a < 0 || a >= kActionCount)
    throw std::runtime_error("kimura-robot: action " + std::to_string(a) + " is outside [0, 3]");
  double command[2], speed[2];
  double reward = 0;
  for (int j = 0; j < 2; ++j) {
    command[j] = kTargets[a][j] * kMaxJointSpeed + (2 * rng().NextDouble() - 1) * kNoise;
    speed[j] = std::clamp(command[j], -kMaxJointSpeed, kMaxJointSpeed);
    reward -= unary_action_penalty_ * std::abs(command[j] - speed[j]);
  }
  const double start0 = arc0_, start1 = arc1_;
  const double dt = internal_time_discretization_;
  const double distance_before = distance_;
  for (double t = 0; t < 1; t += dt) {
    arc0_ = std::clamp(arc0_ + speed[0] * dt, kMinArc0, kMaxArc0);
    arc1_ = std::clamp(arc1_ + speed[1] * dt, kMinArc1, kMaxArc1);
    const bool was_on_ground = tip_on_ground_;
    const double reach_before = tip_reach_;
    RefreshTip();
    // The grounded tip holds: the body slides forward by as much as the reach shrinks.
    if (was_on_ground && tip_on_ground_) distance_ += reach_before - tip_reach_;
  }
  if (compatibility_ == Compatibility::kFixed) reward += distance_ - distance_before;
  const double d0 = arc0_ - start0, d1 = arc1_ - start1;
  if (d0 * d0 + d1 * d1 < kNoMoveThreshold) reward -= no_move_penalty_;
  Observe();
  return reward;
}

}  // namespace rlbridge

RLBRIDGE_REGISTER_ENVIRONMENT(rlbridge::KimurasRobot, "kimura-robot",
                              "crawling robot: a two-joint arm drags a box forward (dotRL KimurasRobot)");
