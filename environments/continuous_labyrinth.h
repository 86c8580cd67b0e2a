// Continuous labyrinth (dotRL ContinuousLabyrinth, COMPONENTS.md §4.5): a point with momentum in the
// square [0, 10]^2 steers around an L-shaped wall to the goal (8, 8).
//
//   state        x, y in [0, 10], vx, vy in [-1, 1] (distance units, per step)
//   observation  [x, y, vx, vy, x + y, |x - y|, x * y, sqrt(x), sqrt(y)]: dotRL's features
//   actions      0: vx -= 0.1, 1: vy += 0.1, 2: vx += 0.1, 3: vy -= 0.1 (others are refused with an error)
//   step         change the velocity, move by it; a move into a wall or out of the square is undone
//                (the point stops: velocity 0) and pays -5; otherwise the velocity is divided by 3
//                (friction) and clamped to [-1, 1]
//   walls        x = 3 for 1 <= y <= 8, and y = 8 for 1 <= x <= 3
//   reward       -1 a step, +10 for the step that reaches the goal (|x - 8| < 0.01, |y - 8| < 0.01,
//                terminal), -5 for a bump
//   start        x, y ~ U[0, 10), vx, vy ~ U[-1, 1); discount 0.9 (dotRL has no parameters)
//
// Decided (`compatibility` = "dotrl" restores dotRL for its traces):
// * dotRL tested a wall against the position before the move only (the vertical wall blocks while
//   the old y is in [1, 8)), so a diagonal move near a wall's end could pass through it, and one
//   starting beside the end but passing it was blocked. Here a move is blocked when its segment
//   meets a wall, ends included: the walls are never crossed.
// * A start inside the goal region (it would be terminal before any step) is drawn again.
// dotRL gives no averages or deviations for this task (the neural agents need bounds instead, §8 #27).
#pragma once

#include "core/component.h"

namespace rlbridge {

class ContinuousLabyrinth final : public Environment<double, int> {
 public:
  static constexpr double kSize = 10;             // the square [0, kSize]^2
  static constexpr double kMaxSpeed = 1;          // per step, each axis
  static constexpr double kAcceleration = 0.1;    // per action
  static constexpr double kFriction = 3;          // the velocity is divided by this after a free move
  static constexpr double kWallX = 3, kWallXFrom = 1, kWallXTo = 8;  // vertical wall x = 3, y in [1, 8]
  static constexpr double kWallY = 8, kWallYFrom = 1, kWallYTo = 3;  // horizontal wall y = 8, x in [1, 3]
  static constexpr double kGoalX = 8, kGoalY = 8, kGoalTolerance = 0.01;
  static constexpr double kStepReward = -1, kGoalReward = 10, kBumpReward = -5;
  static constexpr double kDiscount = 0.9;
  static constexpr int kActionCount = 4;
  static constexpr int kObservationSize = 9;

  enum class Compatibility { kFixed, kDotRL };

  ContinuousLabyrinth();
  EnvironmentDescription<double, int> Description() const override;
  void StartEpisode() override;
  double PerformAction(const Action<int>& action) override;

  // Puts the point at a chosen state (dotRL's StartEpisodeInDefinedState), for tests and evaluation.
  void PlaceAt(double x, double y, double vx, double vy);
  double X() const { return x_; }
  double Y() const { return y_; }
  // Whether the straight move from (x0, y0) to (x1, y1) meets a wall.
  static bool MoveMeetsWall(double x0, double y0, double x1, double y1);

 private:
  // dotRL's test, against the position before the move.
  static bool DotRLWallBlocks(double x0, double y0, double x1, double y1);
  static bool InGoal(double x, double y);
  void Observe();

  Choice<Compatibility> compatibility_{this,
                                       "compatibility",
                                       Compatibility::kFixed,
                                       {{"fixed", Compatibility::kFixed}, {"dotrl", Compatibility::kDotRL}},
                                       "fixed: a move whose segment meets a wall is blocked; dotrl: dotRL's wall "
                                       "test against the old position only (passes walls near their ends)"};

  double x_ = 0, y_ = 0, vx_ = 0, vy_ = 0;
  double bumps_ = 0;
};

}  // namespace rlbridge
