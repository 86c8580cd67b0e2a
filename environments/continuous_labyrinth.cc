#include "environments/continuous_labyrinth.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/registry.h"

namespace rlbridge {

ContinuousLabyrinth::ContinuousLabyrinth() {
  MutableReported().Publish("distance_to_goal", "Euclidean distance from the point to the goal (8, 8)",
                            [this]() -> std::optional<double> { return std::hypot(x_ - kGoalX, y_ - kGoalY); });
  MutableReported().Publish("bumps", "moves into a wall or out of the square this episode", &bumps_);
  Observe();
}

EnvironmentDescription<double, int> ContinuousLabyrinth::Description() const {
  EnvironmentDescription<double, int> description;
  // dotRL's bounds; 3.17 is above sqrt(10) = 3.1623.
  description.state.dimensions = {{.min = 0, .max = kSize},          {.min = 0, .max = kSize},
                                  {.min = -kMaxSpeed, .max = kMaxSpeed}, {.min = -kMaxSpeed, .max = kMaxSpeed},
                                  {.min = 0, .max = 2 * kSize},      {.min = 0, .max = kSize},
                                  {.min = 0, .max = kSize * kSize},  {.min = 0, .max = 3.17},
                                  {.min = 0, .max = 3.17}};
  description.action.dimensions = {{.min = 0, .max = kActionCount - 1}};
  description.reward = {.min = kBumpReward, .max = kGoalReward};
  description.discount = kDiscount;
  return description;
}

bool ContinuousLabyrinth::InGoal(double x, double y) {
  return std::abs(x - kGoalX) < kGoalTolerance && std::abs(y - kGoalY) < kGoalTolerance;
}

void ContinuousLabyrinth::Observe() {
  current_state_.Resize(kObservationSize);
  auto s = current_state_.Values();
  s[0] = x_, s[1] = y_, s[2] = vx_, s[3] = vy_;
  s[4] = x_ + y_, s[5] = std::abs(x_ - y_), s[6] = x_ * y_, s[7] = std::sqrt(x_), s[8] = std::sqrt(y_);
  current_state_.SetTerminal(InGoal(x_, y_));
}

void ContinuousLabyrinth::StartEpisode() {
  do {
    x_ = rng().NextDouble() * kSize;
    y_ = rng().NextDouble() * kSize;
    vx_ = (2 * rng().NextDouble() - 1) * kMaxSpeed;
    vy_ = (2 * rng().NextDouble() - 1) * kMaxSpeed;
  } while (compatibility_ == Compatibility::kFixed && InGoal(x_, y_));
  bumps_ = 0;
  Observe();
}

void ContinuousLabyrinth::PlaceAt(double x, double y, double vx, double vy) {
  if (!(x >= 0 && x <= kSize && y >= 0 && y <= kSize && std::abs(vx) <= kMaxSpeed && std::abs(vy) <= kMaxSpeed))
    throw std::invalid_argument("continuous-labyrinth: (" + std::to_string(x) + ", " + std::to_string(y) + ", " +
                                std::to_string(vx) + ", " + std::to_string(vy) + ") is outside the state space");
  x_ = x, y_ = y, vx_ = vx, vy_ = vy;
  Observe();
}

bool ContinuousLabyrinth::DotRLWallBlocks(double x0, double y0, double x1, double y1) {
  const bool crosses_x = (x0 < kWallX && x1 >= kWallX) || (x0 > kWallX && x1 <= kWallX);
  const bool crosses_y = (y0 < kWallY && y1 >= kWallY) || (y0 > kWallY && y1 <= kWallY);
  return (crosses_x && y0 >= kWallXFrom && y0 < kWallXTo) || (crosses_y && x0 >= kWallYFrom && x0 < kWallYTo);
}

bool ContinuousLabyrinth::MoveMeetsWall(double x0, double y0, double x1, double y1) {
  // A move reaching the wall's line counts as meeting it (dotRL's sides: from x < 3 to x >= 3 and
  // from x > 3 to x <= 3); the crossing point is then on the segment, ends included.
  if ((x0 < kWallX && x1 >= kWallX) || (x0 > kWallX && x1 <= kWallX)) {
    const double y = y0 + (kWallX - x0) * (y1 - y0) / (x1 - x0);
    if (y >= kWallXFrom && y <= kWallXTo) return true;
  }
  if ((y0 < kWallY && y1 >= kWallY) || (y0 > kWallY && y1 <= kWallY)) {
    const double x = x0 + (kWallY - y0) * (x1 - x0) / (y1 - y0);
    if (x >= kWallYFrom && x <= kWallYTo) return true;
  }
  return false;
}

double ContinuousLabyrinth::PerformAction(const Action<int>& action) {
  static constexpr double kDvx[kActionCount] = {-kAcceleration, 0, kAcceleration, 0};
  static constexpr double kDvy[kActionCount] = {0, kAcceleration, 0, -kAcceleration};
  const int a = action.SingleValue();
  if (a < 0 || a >= kActionCount)
    throw std::runtime_error("continuous-labyrinth: action " + std::to_string(a) + " is outside [0, 3]");
  vx_ += kDvx[a];
  vy_ += kDvy[a];
  const double x = x_ + vx_, y = y_ + vy_;
  const bool wall = compatibility_ == Compatibility::kFixed ? MoveMeetsWall(x_, y_, x, y) : DotRLWallBlocks(x_, y_, x, y);
  if (wall || x < 0 || x > kSize || y < 0 || y > kSize) {
    vx_ = vy_ = 0;
    ++bumps_;
    Observe();
    return kBumpReward;
  }
  x_ = x;
  y_ = y;
  vx_ = std::clamp(vx_ / kFriction, -kMaxSpeed, kMaxSpeed);
  vy_ = std::clamp(vy_ / kFriction, -kMaxSpeed, kMaxSpeed);
  Observe();
  return current_state_.IsTerminal() ? kGoalReward : kStepReward;
}

}  // namespace rlbridge

RLBRIDGE_REGISTER_ENVIRONMENT(rlbridge::ContinuousLabyrinth, "continuous-labyrinth",
                              "steer a point with momentum around an L-shaped wall to the goal (dotRL ContinuousLabyrinth)");
