#include "environments/triple_inverted_pendulum.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "core/rng.h"
#include "tests/environments/golden_trace.h"
#include "tests/support/sanitizer_scale.h"

namespace rlbridge {
namespace {

using testing::CloseTo;
using P = TripleInvertedPendulum;

void Set(P& pendulum, const char* name, const std::string& value) {
  pendulum.Parameters().Resolve(name, "triple-inverted-pendulum").SetText(value);
  pendulum.ParametersChanged();
}

double Step(P& pendulum, double force) { return pendulum.PerformAction(Action<double>{force}); }

void ExpectTrace(const char* title, const testing::GoldenTrace& trace, P& pendulum) {
  pendulum.StartEpisode();
  ASSERT_EQ(trace.s0.size(), 8u);
  for (int i = 0; i < 8; ++i) EXPECT_EQ(pendulum.CurrentState()[i], trace.s0[i]) << title << " s0[" << i << "]";
  double sum = 0;
  int t = 0;
  for (const testing::GoldenStep& golden : trace.steps) {
    double reward = 0;
    while (t < golden.t) {  // the trace prints only some steps
      ASSERT_FALSE(pendulum.CurrentState().IsTerminal()) << title << " terminal before t=" << golden.t;
      reward = Step(pendulum, golden.action.at(0));
      sum += reward;
      ++t;
    }
    EXPECT_TRUE(CloseTo(reward, golden.reward)) << title << " t=" << golden.t;
    EXPECT_TRUE(CloseTo(sum, golden.sum)) << title << " t=" << golden.t;
    EXPECT_EQ(pendulum.CurrentState().IsTerminal(), golden.terminal) << title << " t=" << golden.t;
    ASSERT_EQ(golden.state.size(), 8u);
    for (int i = 0; i < 8; ++i)
      EXPECT_TRUE(CloseTo(pendulum.CurrentState()[i], golden.state[i])) << title << " t=" << golden.t << " s" << i;
  }
}

TEST(TripleInvertedPendulumTest, DotRLModeReproducesTheZeroForceTrace) {
  testing::GoldenTrace trace;
  RLBRIDGE_LOAD_GOLDEN("TripleInvertedPendulum, u=0", trace);
  P pendulum;
  Set(pendulum, "compatibility", "dotrl");
  ExpectTrace("u=0", trace, pendulum);
}

TEST(TripleInvertedPendulumTest, DotRLModeReproducesTheUnitForceTraceToItsTerminalStep) {
  testing::GoldenTrace trace;
  RLBRIDGE_LOAD_GOLDEN("TripleInvertedPendulum, u=1", trace);
  P pendulum;
  Set(pendulum, "compatibility", "dotrl");
  ExpectTrace("u=1", trace, pendulum);
  EXPECT_TRUE(pendulum.CurrentState().IsTerminal());
}

// The fixes change the physics measurably from the first step: the trace is dotRL's, not ours.
TEST(TripleInvertedPendulumTest, FixedPhysicsDepartFromTheDotRLTrace) {
  testing::GoldenTrace trace;
  RLBRIDGE_LOAD_GOLDEN("TripleInvertedPendulum, u=1", trace);
  P pendulum;
  pendulum.StartEpisode();
  Step(pendulum, 1);
  const auto& golden = trace.steps.at(0).state;
  EXPECT_FALSE(CloseTo(pendulum.CurrentState()[5], golden[5], 1e-3));  // th1' with the true a10 (#11)
}

// Mechanical energy of the frictionless, unforced system, over 0.1 s (25 steps of 4 ms) from a
// tilted, moving start: dotRL's scheme is first order, so the drift halves with the substep (the
// smallest the parameter allows is 1 ms); it does not with dotRL's C(3,2), whose missing Coriolis
// term is a modelling error, not an integration one.
double EnergyDrift(const char* mode, double substep) {
  P pendulum;
  Set(pendulum, "compatibility", mode);
  Set(pendulum, "friction", "false");
  Set(pendulum, "internal_discretization", std::to_string(substep));
  Set(pendulum, "external_discretization", "0.004");
  pendulum.PlaceAt(P::Vector4(0, 0.1, -0.15, 0.2), P::Vector4(0.3, -0.5, 0.8, -1.5));
  const double start = pendulum.Energy();
  double worst = 0;
  for (int t = 0; t < 25; ++t) {
    Step(pendulum, 0);
    worst = std::max(worst, std::abs(pendulum.Energy() - start));
  }
  return worst;
}

TEST(TripleInvertedPendulumTest, FrictionlessUnforcedSystemConservesEnergy) {
  const double coarse = EnergyDrift("fixed", 0.002), fine = EnergyDrift("fixed", 0.001);
  std::printf("energy drift over 0.1 s, frictionless: %.3g J (2 ms substeps), %.3g J (1 ms)\n", coarse, fine);
  EXPECT_LT(fine, 5e-5);  // of a 3.6 J potential: 1.3e-5 J measured
  EXPECT_NEAR(coarse / fine, 2.0, 0.2);  // first-order convergence towards exact conservation
}

TEST(TripleInvertedPendulumTest, DotRLCoriolisSlipBreaksEnergyConservation) {
  const double coarse = EnergyDrift("dotrl", 0.002), fine = EnergyDrift("dotrl", 0.001);
  std::printf("energy drift over 0.1 s, dotRL's equations: %.3g J (2 ms substeps), %.3g J (1 ms)\n", coarse, fine);
  EXPECT_GT(fine, 0.8 * coarse);  // does not converge away
  EXPECT_GT(fine, 10 * EnergyDrift("fixed", 0.001));
}

// Friction only takes energy out: with the pendulum near rest, no force.
TEST(TripleInvertedPendulumTest, FrictionDissipates) {
  P pendulum;
  pendulum.PlaceAt(P::Vector4(0, 0.05, -0.05, 0.05), P::Vector4(1, -1, 1, -1));
  P frictionless;
  Set(frictionless, "friction", "false");
  frictionless.PlaceAt(pendulum.Positions(), pendulum.Rates());
  for (int t = 0; t < 10; ++t) Step(pendulum, 0), Step(frictionless, 0);
  EXPECT_LT(pendulum.Energy(), frictionless.Energy() - 1e-3);
}

TEST(TripleInvertedPendulumTest, DescribesTheClippingRangeAndChargesForCommandsBeyondIt) {
  P pendulum;
  const auto d = pendulum.Description();
  EXPECT_EQ(*d.action.dimensions.at(0).min, -30);  // dotRL described +-10 while clipping at +-30 (#12)
  EXPECT_EQ(*d.action.dimensions.at(0).max, 30);
  pendulum.StartEpisode();
  P clipped;
  clipped.StartEpisode();
  const double inside = Step(clipped, 30);
  const double beyond = Step(pendulum, 40);
  EXPECT_NEAR(beyond, inside - 0.2 * 10, 1e-12);  // the same motion, plus the penalty
  EXPECT_EQ(pendulum.CurrentState(), clipped.CurrentState());
}

// A rate beyond its described bound ends the episode like leaving the box, so the description holds.
TEST(TripleInvertedPendulumTest, ARateBeyondItsBoundEndsTheEpisode) {
  P pendulum;
  pendulum.PlaceAt(P::Vector4(0, 0, 0, 0), P::Vector4(0, 0, 0, 1.5 * P::kMaxAngularSpeed));
  EXPECT_TRUE(pendulum.CurrentState().IsTerminal());
  pendulum.PlaceAt(P::Vector4(0, 0, 0, 0), P::Vector4(0.5 * P::kMaxCartSpeed, 0, 0, 0));
  EXPECT_FALSE(pendulum.CurrentState().IsTerminal());
}

TEST(TripleInvertedPendulumTest, RefusesCommandsThatAreNotFinite) {
  P pendulum;
  pendulum.StartEpisode();
  EXPECT_THROW(Step(pendulum, std::numeric_limits<double>::quiet_NaN()), std::runtime_error);
  EXPECT_THROW(Step(pendulum, std::numeric_limits<double>::infinity()), std::runtime_error);
}

// 10^5 steps of random commands in [-30, 30] (uniform, and bang-bang held for a few steps, the
// hardest pushes): no NaN, every non-terminal state inside the description, the terminal one
// outside its position/angle box (the rate guard is never what ends an episode), rewards inside.
void RandomRun(bool bang_bang) {
  P pendulum;
  SeededRng policy(bang_bang ? 11 : 12, "agent");
  pendulum.StartEpisode();
  const auto d = pendulum.Description();
  double force = 0;
  int episodes = 0;
  for (long t = 0; t < testing::UnderSanitizers(100000); ++t) {
    if (pendulum.CurrentState().IsTerminal()) pendulum.StartEpisode(), ++episodes;
    if (!bang_bang) {
      force = -30 + 60 * policy.NextDouble();
    } else if (t % 4 == 0) {
      force = policy.NextDouble() < 0.5 ? -30 : 30;
    }
    const double reward = Step(pendulum, force);
    ASSERT_TRUE(reward >= *d.reward.min && reward <= *d.reward.max) << "t=" << t << " reward " << reward;
    const State<double>& s = pendulum.CurrentState();
    for (int i = 0; i < 8; ++i) ASSERT_FALSE(std::isnan(s[i])) << "t=" << t;
    if (!s.IsTerminal()) {
      for (int i = 0; i < 8; ++i)
        ASSERT_TRUE(s[i] >= *d.state.dimensions[i].min && s[i] <= *d.state.dimensions[i].max)
            << "t=" << t << " s" << i << " " << s[i];
    } else {
      bool outside_box = s[0] < *d.state.dimensions[0].min || s[0] > *d.state.dimensions[0].max;
      for (int i = 1; i < 4; ++i) outside_box = outside_box || std::abs(s[i]) > P::kMaxAngle;
      EXPECT_TRUE(outside_box) << "t=" << t << ": ended by the rate guard";
      for (int i = 4; i < 8; ++i) EXPECT_LT(std::abs(s[i]), 0.5 * *d.state.dimensions[i].max) << "t=" << t << " s" << i;
    }
  }
  EXPECT_GT(episodes, testing::UnderSanitizers(100));
}

TEST(TripleInvertedPendulumTest, UniformRandomCommandsKeepEveryStateInsideTheDescription) { RandomRun(false); }
TEST(TripleInvertedPendulumTest, BangBangCommandsKeepEveryStateInsideTheDescription) { RandomRun(true); }

}  // namespace
}  // namespace rlbridge
