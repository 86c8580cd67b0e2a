#include "environments/classic_mountain_car_continuous.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "core/registry.h"

namespace rlbridge {

namespace {

// A number as Gymnasium's step holds it: a Python float, a np.float32 or a np.float64. NumPy 2
// (NEP 50) computes np.float32 with a Python float in float32 (the Python float rounded first), and
// compares them in float32 too; np.float32 with np.float64 is float64; Python floats are doubles.
struct Typed {
  enum class Kind { kPython, kFloat32, kFloat64 };
  double value;
  Kind kind;
};
using Kind = Typed::Kind;

Typed Python(double v) { return {v, Kind::kPython}; }

bool InFloat32(const Typed& a, const Typed& b) {
  return (a.kind == Kind::kFloat32 && b.kind != Kind::kFloat64) || (b.kind == Kind::kFloat32 && a.kind != Kind::kFloat64);
}
Kind ResultKind(const Typed& a, const Typed& b) {
  if (InFloat32(a, b)) return Kind::kFloat32;
  if (a.kind == Kind::kFloat64 || b.kind == Kind::kFloat64) return Kind::kFloat64;
  return Kind::kPython;
}
float F(const Typed& a) { return static_cast<float>(a.value); }

Typed operator+(const Typed& a, const Typed& b) {
  return {InFloat32(a, b) ? double{F(a) + F(b)} : a.value + b.value, ResultKind(a, b)};
}
Typed operator-(const Typed& a, const Typed& b) {
  return {InFloat32(a, b) ? double{F(a) - F(b)} : a.value - b.value, ResultKind(a, b)};
}
Typed operator*(const Typed& a, const Typed& b) {
  return {InFloat32(a, b) ? double{F(a) * F(b)} : a.value * b.value, ResultKind(a, b)};
}
bool operator<(const Typed& a, const Typed& b) { return InFloat32(a, b) ? F(a) < F(b) : a.value < b.value; }
bool operator>(const Typed& a, const Typed& b) { return b < a; }
bool operator>=(const Typed& a, const Typed& b) { return InFloat32(a, b) ? F(a) >= F(b) : a.value >= b.value; }
bool operator==(const Typed& a, const Typed& b) { return InFloat32(a, b) ? F(a) == F(b) : a.value == b.value; }

}  // namespace

MountainCarContinuousV0::MountainCarContinuousV0() {
  MutableReported().Publish("position", "the car's position", &position_);
  MutableReported().Publish("velocity", "the car's velocity (per step)", &velocity_);
  Observe();
}

EnvironmentDescription<double, double> MountainCarContinuousV0::Description() const {
  using classic_control::Float32;
  EnvironmentDescription<double, double> description;
  description.state.dimensions = {{.min = Float32(kMinPosition), .max = Float32(kMaxPosition)},
                                  {.min = Float32(-kMaxSpeed), .max = Float32(kMaxSpeed), .average = 0.0}};
  description.action.dimensions = {{.min = kMinAction, .max = kMaxAction, .average = 0.0}};
  description.reward = {.min = -0.1 * kMaxAction * kMaxAction, .max = 100.0};
  description.discount = discount_factor_;
  return description;
}

void MountainCarContinuousV0::ParametersChanged() {
  if (gymnasium_seed_ >= 0 && gymnasium_seed_ != applied_seed_) SeedLikeGymnasium(gymnasium_seed_.Get());
  applied_seed_ = gymnasium_seed_;
}

void MountainCarContinuousV0::StartEpisode() {
  const double state[2] = {start_.Uniform(BoundRng(), kStartLow, kStartHigh), 0.0};
  SetState(state);
}

void MountainCarContinuousV0::SetState(std::span<const double> state) {
  if (state.size() != 2)
    throw std::invalid_argument("MountainCarContinuous-v0: a state is [position, velocity], 2 values; got " +
                                std::to_string(state.size()));
  position_ = state[0];
  velocity_ = state[1];
  float32_state_ = false;
  Observe();
  current_state_.SetTerminal(false);  // Gymnasium's reset never reports termination
}

double MountainCarContinuousV0::PerformAction(const Action<double>& action) {
  // continuous_mountain_car.py's step, operation for operation and type for type.
  const Typed a{static_cast<float>(action.SingleValue()), Kind::kFloat32};
  const Kind state_kind = float32_state_ ? Kind::kFloat32 : Kind::kFloat64;
  Typed position{position_, state_kind}, velocity{velocity_, state_kind};
  // min(max(a, -1.0), 1.0): Python's max and min return one of their arguments, type and all.
  Typed force = Python(kMinAction) > a ? Python(kMinAction) : a;
  if (Python(kMaxAction) < force) force = Python(kMaxAction);
  const Typed three_p = Python(3) * position;
  velocity = velocity + (force * Python(kPower) - Python(0.0025 * std::cos(three_p.value)));
  if (velocity > Python(kMaxSpeed)) velocity = Python(kMaxSpeed);
  if (velocity < Python(-kMaxSpeed)) velocity = Python(-kMaxSpeed);
  position = position + velocity;
  if (position > Python(kMaxPosition)) position = Python(kMaxPosition);
  if (position < Python(kMinPosition)) position = Python(kMinPosition);
  if (position == Python(kMinPosition) && velocity < Python(0)) velocity = Python(0);
  const bool terminated = position >= Python(kGoalPosition) && velocity >= Python(goal_velocity_);
  // math.pow takes the float32 action as a double; 0 - x is written 0.0 - x to keep -0.0 out.
  const double reward = (terminated ? 100.0 : 0.0) - classic_control::PythonPow(a.value, 2) * 0.1;
  // self.state = np.array([position, velocity], dtype=np.float32)
  position_ = classic_control::Float32(position.value);
  velocity_ = classic_control::Float32(velocity.value);
  float32_state_ = true;
  Observe();
  current_state_.SetTerminal(terminated);
  return reward;
}

void MountainCarContinuousV0::Observe() {
  current_state_.Resize(2);
  current_state_[0] = classic_control::Float32(position_);
  current_state_[1] = classic_control::Float32(velocity_);
  current_state_.SetTerminal(false);
}

}  // namespace rlbridge

RLBRIDGE_REGISTER_ENVIRONMENT(rlbridge::MountainCarContinuousV0, "MountainCarContinuous-v0",
                              "push a car up a hill with a continuous force, Gymnasium's MountainCarContinuous-v0 bit for bit");
