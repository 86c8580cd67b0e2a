// One integrator for every environment: the classic fourth-order Runge-Kutta step (weights 1, 2, 2,
// 1 over 6, dotRL's RungeKutta4Solver, COMPONENTS.md §3.4), so an environment writes only its
// equations of motion.
//
// `derivative(const State& y) -> State` gives dy/dt (time-invariant systems: none of dotRL's
// environments depends on t). State is a fixed-size Eigen vector (Eigen::Matrix<double, N, 1>), so a
// step allocates nothing.
#pragma once

namespace rlbridge::numerics {

template <class State, class Derivative>
State Rk4Step(const Derivative& derivative, const State& y, double dt) {
  const State k1 = derivative(y);
  const State k2 = derivative(State(y + 0.5 * dt * k1));
  const State k3 = derivative(State(y + 0.5 * dt * k2));
  const State k4 = derivative(State(y + dt * k3));
  return y + (dt / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

// dotRL's ODESolver.Solve(eq, y0, t0, t1, h): steps of h while t < t1, t accumulated by repeated
// addition, so the number of steps is what that loop takes (its final partial step never runs).
template <class State, class Derivative>
State Rk4Solve(const Derivative& derivative, State y, double t0, double t1, double h) {
  for (double t = t0; t < t1; t += h) y = Rk4Step(derivative, y, h);
  return y;
}

}  // namespace rlbridge::numerics
