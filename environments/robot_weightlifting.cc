#include "environments/robot_weightlifting.h"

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

constexpr double kPi = std::numbers::pi;

struct Point {
  double x, y;
};

// The rig the last link must not cross (§4.9): the pole, the cantilever and the crossbeam.
constexpr Point kRig[3][2] = {{{-1.5, -3}, {-1.5, 0}}, {{-1.5, -1}, {-0.5, 0}}, {{-1.5, 0}, {0, 0}}};

double Cross(Point o, Point a, Point b) { return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x); }
bool Opposite(double a, double b) { return (a > 0 && b < 0) || (a < 0 && b > 0); }
// Segments ab and cd cross when each one's ends lie strictly on opposite sides of the other.
bool Cross(Point a, Point b, Point c, Point d) {
  return Opposite(Cross(a, b, c), Cross(a, b, d)) && Opposite(Cross(c, d, a), Cross(c, d, b));
}

// The joint positions j1, j2, j3 (the ends of links 1, 2 and 3).
struct Joints {
  Point j[3];
};
Joints JointsOf(const RobotWeightlifting::Vector& s) {
  const double a1 = s[0], a12 = s[0] + s[1], a123 = s[0] + s[1] + s[2];
  Joints joints;
  joints.j[0] = {std::cos(a1), std::sin(a1)};
  joints.j[1] = {joints.j[0].x + std::cos(a12), joints.j[0].y + std::sin(a12)};
  joints.j[2] = {joints.j[1].x + std::cos(a123), joints.j[1].y + std::sin(a123)};
  return joints;
}

}  // namespace

RobotWeightlifting::RobotWeightlifting() {
  MutableReported().Publish("load", "the load (kg) of this episode", &load_);
  MutableReported().Publish("tip_height", "height (m) of the load above the mount", &tip_height_);
  StartEpisodeWithLoad(0);
}

EnvironmentDescription<double, double> RobotWeightlifting::Description() const {
  EnvironmentDescription<double, double> description;
  // dotRL gives no bounds: velocities have none, and a crash state lies beyond max_arc (§4.9).
  for (double std_dev : {3.0, 2.0, 3.0, 2.0, 3.0, 2.0})
    description.state.dimensions.push_back({.average = 0.0, .standard_deviation = std_dev});
  description.action.dimensions.assign(3, {.min = -kDescribedTorque, .max = kDescribedTorque});
  if (reward_range_ == RewardRange::kDotRL) {
    description.reward = {.min = -4.0, .max = 4.0};
  } else {
    // Outside a crash every |θ_i| <= max_arc, so the absolute angles deviate from π/2 by at most
    // π/2 + k·max_arc and the distances of the joints from upright add up to at most 12: the
    // standard reward is >= 10 - 5 - 5/(3π)(3π/2 + 6 max_arc) - 2 max_arc. Its maximum, 10, is the
    // goal pose. Described actions clip by at most 50 - max_tau per joint.
    const double standard_min = 2.5 - (10 / kPi + 2) * max_arc_;
    const double clipped = 3 * std::max(0.0, kDescribedTorque - max_tau_);
    description.reward = {.min = std::min(-crush_penalty_.Get(), standard_min) - tau_penalty_ * clipped,
                          .max = std::max(10.0, goal_works_ ? goal_reward_.Get() : 10.0)};
  }
  description.discount = discount_factor_;
  return description;
}

void RobotWeightlifting::StartEpisode() {
  rng().NextDouble();  // dotRL draws once and discards it
  StartEpisodeWithLoad(rng().NextDouble() < 0.5 ? min_load_ : max_load_);
}

void RobotWeightlifting::StartEpisodeWithLoad(double load) {
  load_ = load;
  state_ << 0, -kPi / 2, -kPi / 2, 0, 0, 0;
  Observe();
  current_state_.SetTerminal(false);
}

Eigen::Matrix3d RobotWeightlifting::MassMatrix(const Vector& y) const {
  const double m = load_ + 0.5;
  const double c2 = std::cos(y[1]), c3 = std::cos(y[2]), c23 = std::cos(y[1] + y[2]);
  const double b12 = 1 + c2 + m * (2 + c2 + c23 + 2 * c3), b13 = m * (1 + c23 + c3), b23 = m * (1 + c3);
  Eigen::Matrix3d b;
  b << 3 + 2 * c2 + m * (3 + 2 * c2 + 2 * c23 + 2 * c3), b12, b13,  //
      b12, 1 + m * (2 + 2 * c3), b23,                                //
      b13, b23, m;
  return b;
}

double RobotWeightlifting::Energy() const {
  const double m = load_ + 0.5;
  const Joints joints = JointsOf(state_);
  const Eigen::Vector3d w = state_.tail<3>();
  return 0.5 * w.dot(MassMatrix(state_) * w) + kG * (joints.j[0].y + joints.j[1].y + m * joints.j[2].y);
}

// B(θ) θ'' = τ - C(θ, θ') - h(θ): the arm's Lagrange equations (§4.9's B, C and h).
RobotWeightlifting::Vector RobotWeightlifting::Derivative(const Vector& y, const Eigen::Vector3d& torque) const {
  const double m = load_ + 0.5;
  const double w1 = y[3], w2 = y[4], w3 = y[5];
  const double s2 = std::sin(y[1]), s3 = std::sin(y[2]), s23 = std::sin(y[1] + y[2]);
  const double c1 = std::cos(y[0]), c12 = std::cos(y[0] + y[1]), c123 = std::cos(y[0] + y[1] + y[2]);
  const Eigen::Vector3d gravity{kG * ((2 + m) * c1 + (1 + m) * c12 + m * c123), kG * ((1 + m) * c12 + m * c123),
                                kG * m * c123};
  const Eigen::Vector3d coriolis{
      w1 * w2 * (-2 * s2 - m * (2 * s2 + 2 * s23)) - w1 * w3 * m * (2 * s23 + 2 * s3) +
          w2 * w2 * (-s2 - m * (s2 + s23)) - w2 * w3 * m * (2 * s23 + 2 * s3) - w3 * w3 * m * (s23 + s3),
      w1 * w1 * (s2 + m * (s2 + s23)) - 2 * m * s3 * w1 * w3 - 2 * m * s3 * w2 * w3 - m * s3 * w3 * w3,
      m * w1 * w1 * (s23 + s3) + 2 * m * s3 * w1 * w2 + m * s3 * w2 * w2};
  Vector derivative;
  derivative.head<3>() = y.tail<3>();
  derivative.tail<3>() = numerics::SolveSymmetric(MassMatrix(y), torque - coriolis - gravity);
  return derivative;
}

double RobotWeightlifting::PerformAction(const Action<double>& action) {
  if (action.Dimensionality() != 3)
    throw std::invalid_argument("robot-weightlifting: an action has 3 torques, got " +
                                std::to_string(action.Dimensionality()));
  Eigen::Vector3d torque;
  double clipped_off = 0;
  for (int i = 0; i < 3; ++i) {
    const double u = action[i];
    if (!std::isfinite(u))
      throw std::invalid_argument("robot-weightlifting: torque " + std::to_string(i) + " is " + std::to_string(u) +
                                  "; torques must be finite (they are clipped to ±max_tau)");
    torque[i] = std::clamp(u, -max_tau_.Get(), max_tau_.Get());
    clipped_off += std::abs(u - torque[i]);
  }
  const auto derivative = [this, &torque](const Vector& y) { return Derivative(y, torque); };
  const double ext = external_discretization_;
  if (integrator_ == Integrator::kDotRL) {
    const double step = internal_discretization_;
    for (double t = 0; t < ext; t += step) {
      const double dt = std::min(step, ext - t);
      const Eigen::Vector3d acceleration = derivative(state_).tail<3>();
      state_.head<3>() += state_.tail<3>() * dt + 0.5 * acceleration * dt * dt;
      state_.tail<3>() += acceleration * dt;
    }
  } else {
    const double h = ext / rk4_steps_;
    for (int i = 0; i < rk4_steps_; ++i) state_ = numerics::Rk4Step(derivative, state_, h);
  }
  if (state_.hasNaN()) state_ << kNaNAngle, kNaNAngle, kNaNAngle, 0, 0, 0;

  double reward = -tau_penalty_ * clipped_off;
  bool terminal = true;
  if (!StateIsOk()) {
    reward -= crush_penalty_;
  } else if (goal_works_ && AtGoal()) {
    reward += goal_reward_;
  } else {
    reward += StandardReward();
    terminal = false;
  }
  Observe();
  current_state_.SetTerminal(terminal);
  return reward;
}

bool RobotWeightlifting::StateIsOk() const {
  for (int i = 0; i < 3; ++i)
    if (std::abs(state_[i]) > max_arc_) return false;
  const Joints joints = JointsOf(state_);
  const Point j1 = joints.j[0], j2 = joints.j[1], j3 = joints.j[2];
  for (const auto& segment : kRig)
    if (Cross(j2, j3, segment[0], segment[1])) return false;
  return !Cross(j2, j3, Point{0, 0}, j1);
}

bool RobotWeightlifting::AtGoal() const {
  return std::abs(state_[0] - kPi / 2) < kGoalAngle && std::abs(state_[1]) < kGoalAngle &&
         std::abs(state_[2]) < kGoalAngle && std::abs(state_[3]) < kGoalSpeed && std::abs(state_[4]) < kGoalSpeed &&
         std::abs(state_[5]) < kGoalSpeed;
}

// 10 at the goal pose, less for each joint's distance from its upright place (0, k) and each link's
// angle from vertical, and less again for bending the elbow or wrist forwards (§4.9).
double RobotWeightlifting::StandardReward() const {
  const Joints joints = JointsOf(state_);
  double distance = 0, angle = 0, absolute = 0;
  for (int k = 0; k < 3; ++k) {
    distance += std::hypot(joints.j[k].x, joints.j[k].y - (k + 1));
    absolute += state_[k];
    angle += std::abs(kPi / 2 - absolute);
  }
  double reward = 10 - 5.0 / 12.0 * distance - 5.0 / (3 * kPi) * angle;
  if (state_[1] > 0 || state_[2] > 0) reward -= 2 * std::max(state_[1], state_[2]);
  return reward;
}

void RobotWeightlifting::Observe() {
  current_state_.Resize(6);
  double angle = 0, speed = 0;
  for (int k = 0; k < 3; ++k) {
    angle += state_[k];
    speed += state_[3 + k];
    current_state_[2 * k] = angle;
    current_state_[2 * k + 1] = speed;
  }
  tip_height_ = JointsOf(state_).j[2].y;
}

}  // namespace rlbridge

RLBRIDGE_REGISTER_ENVIRONMENT(rlbridge::RobotWeightlifting, "robot-weightlifting",
                              "lift a load with a three-link arm without hitting the rig (dotRL RobotWeightlifting)");
