// The double inverted pendulum's physics against what must hold of any correct Lagrangian model:
// its equilibria, energy conservation, the report's closed-form linearisation, and (proving the
// dynamics and the sign conventions together) an LQR controller designed on that linearisation
// balancing the nonlinear system.
#include "environments/double_inverted_pendulum.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "core/rng.h"
#include "environments/numerics/rk4.h"

namespace rlbridge {
namespace {

using P = DoubleInvertedPendulum;
using Vector6 = P::Vector6;
using Matrix6 = Eigen::Matrix<double, 6, 6>;

void Set(P& pendulum, const char* name, const std::string& value) {
  pendulum.Parameters().Resolve(name, "double-inverted-pendulum").SetText(value);
  pendulum.ParametersChanged();
}

double Step(P& pendulum, double force) { return pendulum.PerformAction(Action<double>{force}); }

Vector6 Make(double x, double th1, double th2, double dx, double dth1, double dth2) {
  Vector6 s;
  s << x, th1, th2, dx, dth1, dth2;
  return s;
}

// The report's closed form (see the header): A = [0, I; D(0)^-1 diag(0, f1, f2), 0], B = [0; D(0)^-1 H],
// its coefficients written out here from the constants, independently of the environment's code.
void ClosedFormLinearisation(Matrix6& a, Vector6& b) {
  const double l1 = P::kLength1 / 2, l2 = P::kLength2 / 2;
  const double i1 = P::kMass1 * P::kLength1 * P::kLength1 / 12, i2 = P::kMass2 * P::kLength2 * P::kLength2 / 12;
  Eigen::Matrix3d d0;
  d0 << P::kCartMass + P::kMass1 + P::kMass2, P::kMass1 * l1 + P::kMass2 * P::kLength1, P::kMass2 * l2,  //
      P::kMass1 * l1 + P::kMass2 * P::kLength1, P::kMass1 * l1 * l1 + P::kMass2 * P::kLength1 * P::kLength1 + i1,
      P::kMass2 * P::kLength1 * l2,  //
      P::kMass2 * l2, P::kMass2 * P::kLength1 * l2, P::kMass2 * l2 * l2 + i2;
  const Eigen::Vector3d f(0, (P::kMass1 * l1 + P::kMass2 * P::kLength1) * P::kGravity, P::kMass2 * l2 * P::kGravity);
  a.setZero();
  a.topRightCorner<3, 3>().setIdentity();
  a.bottomLeftCorner<3, 3>() = d0.inverse() * f.asDiagonal().toDenseMatrix();  // a 3x3 test-side inverse is fine
  b.setZero();
  b.tail<3>() = d0.inverse() * Eigen::Vector3d(1, 0, 0);
}

TEST(DoubleInvertedPendulumTest, UprightAtRestWithoutForceStaysUpright) {
  P pendulum;
  pendulum.PlaceAt(Vector6::Zero());
  for (int t = 0; t < 50; ++t) {  // 1 s
    EXPECT_EQ(Step(pendulum, 0), 1);
    ASSERT_FALSE(pendulum.CurrentState().IsTerminal());
  }
  // sin 0 is exactly 0: the unstable equilibrium is kept to the last bit.
  EXPECT_EQ(pendulum.StateVector(), Vector6::Zero());
}

TEST(DoubleInvertedPendulumTest, HangingAtRestWithoutForceStaysHanging) {
  P pendulum;
  Set(pendulum, "task", "swing-up");
  pendulum.StartEpisode();
  EXPECT_EQ(pendulum.StateVector(), Make(0, P::kPi, P::kPi, 0, 0, 0));
  double worst = 0;
  for (int t = 0; t < 500; ++t) {  // 10 s
    EXPECT_NEAR(Step(pendulum, 0), 0, 1e-12);  // the tip at its lowest
    const Vector6& s = pendulum.StateVector();
    const double deviation = std::max({std::abs(s[0]), std::abs(std::remainder(s[1] - P::kPi, 2 * P::kPi)),
                                       std::abs(std::remainder(s[2] - P::kPi, 2 * P::kPi)), s.tail<3>().cwiseAbs().maxCoeff()});
    worst = std::max(worst, deviation);
  }
  // sin(pi) is 1.2e-16 in doubles: the stable equilibrium stays within rounding of it.
  EXPECT_LT(worst, 1e-12);
}


// The swing-up reward is the upper tip's height, L1 cos th1 + L2 cos th2, onto [0, 1]: with the
// first link up and the second hanging, the tip is L2 - L1 below the top of link 1.
TEST(DoubleInvertedPendulumTest, SwingUpRewardIsTheHeightOfTheTipOfBothLinks) {
  P pendulum;
  Set(pendulum, "task", "swing-up");
  for (const Vector6& start : {Make(0, 0, P::kPi, 0, 0, 0), Make(0, P::kPi, 0, 0, 0, 0), Make(0, 0.4, -1.1, 0, 0, 0)}) {
    pendulum.PlaceAt(start);
    const double reward = Step(pendulum, 0);
    const Vector6& s = pendulum.StateVector();
    const double height = P::kLength1 * std::cos(s[1]) + P::kLength2 * std::cos(s[2]);
    EXPECT_NEAR(reward, 0.5 * (1 + height / (P::kLength1 + P::kLength2)), 1e-12) << "from " << start.transpose();
  }
  pendulum.PlaceAt(Make(0, 0, P::kPi, 0, 0, 0));
  EXPECT_NEAR(Step(pendulum, 0), 0.5 * (1 + (P::kLength1 - P::kLength2) / (P::kLength1 + P::kLength2)), 1e-3);
}

// The mass matrix and the potential, against the kinematics of a cart and two uniform rods written
// out directly (centre of link 1 at x + l1 sin th1, height l1 cos th1; link 2's at the end of link
// 1 plus l2 along th2): the energy the environment computes is that of the bodies.
TEST(DoubleInvertedPendulumTest, EnergyIsThatOfTheCartAndTwoRods) {
  SeededRng draw(9, "test");
  const double l1 = P::kLength1 / 2, l2 = P::kLength2 / 2;
  const double i1 = P::kMass1 * P::kLength1 * P::kLength1 / 12, i2 = P::kMass2 * P::kLength2 * P::kLength2 / 12;
  for (int trial = 0; trial < 100; ++trial) {
    Vector6 s;
    for (int i = 0; i < 6; ++i) s[i] = (i == 1 || i == 2 ? 2 * P::kPi : 4) * (draw.NextDouble() - 0.5);
    const double x = s[0], a = s[1], b = s[2], dx = s[3], da = s[4], db = s[5];
    const double v1x = dx + l1 * std::cos(a) * da, v1y = -l1 * std::sin(a) * da;
    const double v2x = dx + P::kLength1 * std::cos(a) * da + l2 * std::cos(b) * db;
    const double v2y = -P::kLength1 * std::sin(a) * da - l2 * std::sin(b) * db;
    const double kinetic = 0.5 * P::kCartMass * dx * dx + 0.5 * P::kMass1 * (v1x * v1x + v1y * v1y) +
                           0.5 * i1 * da * da + 0.5 * P::kMass2 * (v2x * v2x + v2y * v2y) + 0.5 * i2 * db * db;
    const double potential =
        P::kGravity * (P::kMass1 * l1 * std::cos(a) + P::kMass2 * (P::kLength1 * std::cos(a) + l2 * std::cos(b)));
    EXPECT_NEAR(P::Energy(s), kinetic + potential, 1e-12 * (1 + std::abs(kinetic + potential))) << "x=" << x;
  }
}

// Frictionless and unforced (the report's model has no friction), energy is conserved up to RK4's
// error: the drift over 2 s from a swinging start falls ~2^4 when the step halves.
double EnergyDrift(double time_step) {
  P pendulum;
  Set(pendulum, "task", "swing-up");
  Set(pendulum, "time_step", std::to_string(time_step));
  pendulum.PlaceAt(Make(0, 2.5, -2.8, 0.5, 1.0, -2.0));
  const double start = P::Energy(pendulum.StateVector());
  double worst = 0;
  for (int t = 0; t < static_cast<int>(std::lround(2 / time_step)); ++t) {
    Step(pendulum, 0);
    if (pendulum.CurrentState().IsTerminal()) return std::numeric_limits<double>::infinity();  // left the track
    worst = std::max(worst, std::abs(P::Energy(pendulum.StateVector()) - start));
  }
  return worst;
}

TEST(DoubleInvertedPendulumTest, FrictionlessUnforcedSystemConservesEnergy) {
  const double coarse = EnergyDrift(0.005), fine = EnergyDrift(0.0025);
  std::printf("energy drift over 2 s: %.3g J (5 ms RK4), %.3g J (2.5 ms)\n", coarse, fine);
  EXPECT_LT(coarse, 1e-4);  // of a swing of ~10 J
  EXPECT_GT(coarse / fine, 8);  // fourth order: ~16
}

// The force does work F x' on the cart and nothing else changes the energy.
TEST(DoubleInvertedPendulumTest, ForceChangesEnergyByItsWork) {
  Vector6 s = Make(0, 0.3, -0.2, 0, 0, 0);
  const double force = 5, dt = 1e-4;
  double work = 0;
  const double start = P::Energy(s);
  const auto derivative = [force](const Vector6& y) { return P::Derivative(y, force); };
  for (int i = 0; i < 2000; ++i) {  // 0.2 s, the work by the trapezoidal rule
    const double before = s[3];
    s = numerics::Rk4Step(derivative, s, dt);
    work += force * 0.5 * (before + s[3]) * dt;
  }
  EXPECT_GT(std::abs(work), 0.01);
  EXPECT_NEAR(P::Energy(s) - start, work, 1e-6);
}

// The environment's dynamics, differentiated numerically at the upright rest state, are the
// report's closed-form A and B.
TEST(DoubleInvertedPendulumTest, LinearisationAtUprightMatchesTheClosedForm) {
  Matrix6 a_closed;
  Vector6 b_closed;
  ClosedFormLinearisation(a_closed, b_closed);
  const double h = 1e-6;
  Matrix6 a;
  for (int j = 0; j < 6; ++j) {
    Vector6 e = Vector6::Zero();
    e[j] = h;
    a.col(j) = (P::Derivative(e, 0) - P::Derivative(-e, 0)) / (2 * h);
  }
  const Vector6 b = (P::Derivative(Vector6::Zero(), h) - P::Derivative(Vector6::Zero(), -h)) / (2 * h);
  EXPECT_LT((a - a_closed).cwiseAbs().maxCoeff(), 1e-6) << a << "\n\n" << a_closed;
  EXPECT_LT((b - b_closed).cwiseAbs().maxCoeff(), 1e-6) << b.transpose() << "\n" << b_closed.transpose();
  // The upright state is unstable (a positive real eigenvalue), as it must be.
  EXPECT_GT(Eigen::EigenSolver<Matrix6>(a_closed).eigenvalues().real().maxCoeff(), 1);
}

// Over a short horizon from a small tilt and push, the nonlinear system follows the linear model
// x' = A x + B u (both integrated alike). The model is odd under mirroring (x, th -> -x, -th with
// u -> -u), so it has no second-order terms: the gap is third order in the size of the start.
double LinearGap(double scale) {
  Matrix6 a;
  Vector6 b;
  ClosedFormLinearisation(a, b);
  const double force = 0.5 * scale;
  const Vector6 start = scale * Make(0.01, 0.02, -0.015, 0, 0.05, -0.02);
  P pendulum;
  pendulum.PlaceAt(start);
  Vector6 linear = start;
  const auto model = [&](const Vector6& y) { return Vector6(a * y + b * force); };
  double gap = 0;
  for (int t = 0; t < 10; ++t) {  // 0.2 s
    Step(pendulum, force);
    for (int i = 0; i < 4; ++i) linear = numerics::Rk4Step(model, linear, 0.005);
    gap = std::max(gap, (pendulum.StateVector() - linear).cwiseAbs().maxCoeff() / scale);
  }
  return gap;
}

TEST(DoubleInvertedPendulumTest, SmallAnglesFollowTheLinearisedModel) {
  const double small = LinearGap(0.1), smaller = LinearGap(0.05);
  std::printf("nonlinear vs linear over 0.2 s, relative gap: %.3g (start x0.1), %.3g (x0.05)\n", small, smaller);
  EXPECT_LT(small, 1e-3);
  EXPECT_NEAR(small / smaller, 4, 0.4);  // the relative gap quarters when the start halves
}

// An LQR controller for the discrete-time system: A_d, B_d by differencing one environment step at
// upright (so the controller sees exactly the simulated sampling), the discrete algebraic Riccati
// equation iterated to a fixed point, u = -K s. Weights: the report's Q = diag(5, 50, 50, 20, 700,
// 700), R = 1 [inferred, as recalled]. It balances 10^4 steps (200 s) from a tilt, and the state
// converges to rest upright. (The force stays inside the +-20 N bound from this start.)
TEST(DoubleInvertedPendulumTest, LqrFromTheLinearisationBalancesForTenThousandSteps) {
  P pendulum;
  const double h = 1e-6;
  const auto step_from = [&](const Vector6& s, double force) {
    pendulum.PlaceAt(s);
    Step(pendulum, force);
    return Vector6(pendulum.StateVector());
  };
  Matrix6 ad;
  for (int j = 0; j < 6; ++j) {
    Vector6 e = Vector6::Zero();
    e[j] = h;
    ad.col(j) = (step_from(e, 0) - step_from(-e, 0)) / (2 * h);
  }
  const Vector6 bd = (step_from(Vector6::Zero(), h) - step_from(Vector6::Zero(), -h)) / (2 * h);
  Matrix6 q = Matrix6::Zero();
  q.diagonal() << 5, 50, 50, 20, 700, 700;
  const double r = 1;
  Matrix6 p = q;
  Eigen::Matrix<double, 1, 6> k;
  for (int iteration = 0; iteration < 100000; ++iteration) {
    k = (bd.transpose() * p * ad) / (r + bd.dot(p * bd));
    const Matrix6 next = q + ad.transpose() * p * (ad - bd * k);
    const double change = (next - p).cwiseAbs().maxCoeff();
    p = 0.5 * (next + next.transpose());
    if (change < 1e-9 * p.cwiseAbs().maxCoeff()) break;
  }
  const Matrix6 closed_loop = ad - bd * k;
  ASSERT_LT(Eigen::EigenSolver<Matrix6>(closed_loop).eigenvalues().cwiseAbs().maxCoeff(), 1) << k;

  pendulum.PlaceAt(Make(0, 0.03, -0.02, 0, 0, 0));
  double worst_angle = 0, worst_force = 0;
  for (int t = 0; t < 10000; ++t) {
    const double force = -k.dot(pendulum.StateVector());
    worst_force = std::max(worst_force, std::abs(force));
    ASSERT_EQ(Step(pendulum, force), 1) << "fell at step " << t;
    ASSERT_FALSE(pendulum.CurrentState().IsTerminal()) << "t=" << t;
    worst_angle = std::max({worst_angle, std::abs(pendulum.StateVector()[1]), std::abs(pendulum.StateVector()[2])});
  }
  std::printf("LQR K = [%s], largest |force| %.2f N, largest |angle| %.3f rad\n",
              [&] {
                std::string text;
                for (int i = 0; i < 6; ++i) text += (i ? " " : "") + std::to_string(k[i]);
                return text;
              }().c_str(),
              worst_force, worst_angle);
  EXPECT_LT(pendulum.StateVector().cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_LE(worst_force, 20);
}

TEST(DoubleInvertedPendulumTest, BalanceStartsNearUprightAndEndsOutsideTheBox) {
  P pendulum;
  SeededRng rng(3, "environment");
  pendulum.BindRng(rng);
  pendulum.StartEpisode();
  const Vector6& s = pendulum.StateVector();
  EXPECT_LE(std::abs(s[1]), P::kStartAngle);
  EXPECT_LE(std::abs(s[2]), P::kStartAngle);
  EXPECT_NE(s[1], 0);
  EXPECT_FALSE(pendulum.CurrentState().IsTerminal());
  int t = 0;
  double reward = 1;
  while (!pendulum.CurrentState().IsTerminal() && t < 1000) reward = Step(pendulum, 0), ++t;
  EXPECT_TRUE(pendulum.CurrentState().IsTerminal());  // unforced, it falls
  EXPECT_EQ(reward, 0);
  EXPECT_GT(std::max(std::abs(s[1]), std::abs(s[2])), P::kBalanceAngle);
}

TEST(DoubleInvertedPendulumTest, ClipsTheForceAndRefusesNonFiniteOnes) {
  P clipped, at_bound;
  clipped.PlaceAt(Vector6::Zero());
  at_bound.PlaceAt(Vector6::Zero());
  Step(clipped, 500);
  Step(at_bound, 20);
  EXPECT_EQ(clipped.StateVector(), at_bound.StateVector());
  EXPECT_GT(clipped.StateVector()[3], 0);  // a push to +x moves the cart to +x
  EXPECT_THROW(Step(clipped, std::numeric_limits<double>::quiet_NaN()), std::runtime_error);
  EXPECT_THROW(Step(clipped, std::numeric_limits<double>::infinity()), std::runtime_error);
}

// 2 x 10^4 steps of random bang-bang forces in the swing-up task: no NaN, every state an agent
// acts in is inside the description, rewards in [0, 1], and the pendulum does swing up now and then.
TEST(DoubleInvertedPendulumTest, RandomForcesKeepEveryStateInsideTheDescription) {
  P pendulum;
  Set(pendulum, "task", "swing-up");
  SeededRng rng(7, "environment"), policy(7, "agent");
  pendulum.BindRng(rng);
  pendulum.StartEpisode();
  const auto d = pendulum.Description();
  double force = 0, best = 0;
  int episodes = 0;
  for (int t = 0; t < 20000; ++t) {
    if (pendulum.CurrentState().IsTerminal()) pendulum.StartEpisode(), ++episodes;
    if (t % 10 == 0) force = policy.NextDouble() < 0.5 ? -20 : 20;
    const double reward = Step(pendulum, force);
    ASSERT_TRUE(reward >= 0 && reward <= 1) << reward;
    best = std::max(best, reward);
    const State<double>& s = pendulum.CurrentState();
    for (int i = 0; i < 6; ++i) ASSERT_FALSE(std::isnan(s[i]));
    if (s.IsTerminal()) continue;
    for (int i = 0; i < 6; ++i)
      ASSERT_TRUE(s[i] >= *d.state.dimensions[i].min && s[i] <= *d.state.dimensions[i].max) << "s" << i << " " << s[i];
  }
  EXPECT_GT(episodes, 5);
  EXPECT_GT(best, 0.5);  // the tip above the cart at least once
}

}  // namespace
}  // namespace rlbridge
