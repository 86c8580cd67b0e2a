// Half-Cheetah against dotRL's golden traces, and its behaviour where no trace reaches: robustness
// under random actions, contacts, clipping, the control modes and the reported values.
#include "environments/half_cheetah.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "core/rng.h"
#include "tests/environments/golden_trace.h"
#include "tests/support/sanitizer_scale.h"

namespace rlbridge {
namespace {

using half_cheetah::kJoints;

void Set(HalfCheetah& cheetah, const char* name, const std::string& value) {
  cheetah.Parameters().Resolve(name, "half-cheetah").SetText(value);
  cheetah.ParametersChanged();
}

Action<double> Constant(double value) {
  Action<double> action(6);
  for (int i = 0; i < 6; ++i) action[i] = value;
  return action;
}

Action<double> SineAction(int t) {
  Action<double> action(6);
  for (int i = 0; i < 6; ++i) action[i] = 0.8 * std::sin(0.3 * t + i);
  return action;
}

// The tolerance at step t, from golden/halfcheetah_sensitivity.txt: under the sinusoidal gait a
// 1e-12 error in one joint grows to at most 4e-11 by t = 20, 2.3e-10 by t = 50, 2.4e-9 by t = 100 and
// 1.9e-7 by t = 200 (the zero-action run shrinks it). A port differs from Mono only in libm's last
// bits (about 1e-16, e.g. sin near pi), far below 1e-12, so a correct port stays under that growth
// curve; the tolerance is the curve times 2.5 to 5. Any modelling slip (a wrong case, sign or order of
// events) shows at 1e-3 or more within a few steps. Measured with glibc: 0 (bit for bit) to t = 50,
// 7e-14 at t = 100 and 8e-11 at t = 200.
double Tolerance(int t) {
  if (t <= 20) return 1e-10;
  if (t <= 50) return 1e-9;
  if (t <= 100) return 1e-8;
  return 1e-6;
}

template <class ActionAt>
void ExpectTrace(const testing::GoldenTrace& trace, ActionAt action_at) {
  HalfCheetah cheetah;
  ASSERT_EQ(trace.s0.size(), 31u);
  for (std::size_t i = 0; i < trace.s0.size(); ++i)
    EXPECT_NEAR(cheetah.CurrentState()[i], trace.s0[i], 1e-15) << trace.title << " s0[" << i << "]";
  double sum = 0, reward = 0;
  int t = 0;
  for (const testing::GoldenStep& golden : trace.steps) {
    while (t < golden.t) {
      ++t;
      const Action<double> action = action_at(t);
      reward = cheetah.PerformAction(action);
      sum += reward;
      if (t == golden.t) {
        for (int i = 0; i < 6; ++i) ASSERT_EQ(action[i], golden.action.at(i)) << "the test's action differs";
      }
    }
    const std::string where = trace.title + ", t=" + std::to_string(t);
    EXPECT_NEAR(reward, golden.reward, Tolerance(t)) << where;
    EXPECT_NEAR(sum, golden.sum, Tolerance(t) * t) << where;
    EXPECT_EQ(cheetah.CurrentState().IsTerminal(), golden.terminal) << where;
    ASSERT_EQ(golden.state.size(), 31u);
    for (std::size_t i = 0; i < golden.state.size(); ++i)
      EXPECT_NEAR(cheetah.CurrentState()[i], golden.state[i], Tolerance(t)) << where << " s[" << i << "]";
  }
}

TEST(HalfCheetahTest, ReproducesTheZeroActionTraceToStep100) {
  testing::GoldenTrace trace;
  RLBRIDGE_LOAD_GOLDEN("HalfCheetah, zero action", trace);
  ExpectTrace(trace, [](int) { return Constant(0); });
}

// Free fall, both feet landing (t = 10), standing, a limit engaged: every event kind of the walker.
TEST(HalfCheetahTest, ReproducesTheSinusoidalGaitTraceToStep200) {
  testing::GoldenTrace trace;
  RLBRIDGE_LOAD_GOLDEN("HalfCheetah, a_i(t)=0.8*sin(0.3*t+i)", trace);
  ExpectTrace(trace, SineAction);
}

TEST(HalfCheetahTest, StartIsDeterministicAndRepeatsAfterAnEpisode) {
  HalfCheetah cheetah;
  const State<double> start = cheetah.CurrentState();
  for (int t = 1; t <= 50; ++t) cheetah.PerformAction(SineAction(t));
  cheetah.StartEpisode();
  EXPECT_EQ(cheetah.CurrentState(), start);
  EXPECT_EQ(cheetah.DistanceTravelled(), 0);
}

// 10^5 steps from five seeds of random actions in [-1, 1] (uniform, and bang-bang in every other
// episode), in episodes of 1000 steps (20 s):
// the state stays finite (never terminal), no solver limit is hit, and after every step no joint
// sinks into the ground. The model has a little slack: an impact's rollback assumes the acceleration
// constant over the step, so a standing joint is pinned a little off y = 0 (the zero-action trace
// has the front foot standing at y = -5.8e-7, dotRL's own), and a joint lifting off starts from
// there. Measured: at worst 0.52 mm below, always standing or moving up; a joint falling through the
// ground would pass 1 mm within a substep.
TEST(HalfCheetahTest, RandomActionsKeepTheStateFiniteAndTheBodyAboveTheGround) {
  constexpr double kGroundSlack = 1e-3;  // m
  double lowest = std::numeric_limits<double>::infinity();
  long steps = 0;
  for (std::uint64_t seed = 1; seed <= static_cast<std::uint64_t>(testing::UnderSanitizers(5)); ++seed) {
    HalfCheetah cheetah;
    SeededRng policy(seed, "agent");
    Action<double> action(6);
    for (int episode = 0; episode < 20; ++episode) {
      cheetah.StartEpisode();
      for (int t = 0; t < 1000; ++t, ++steps) {
        // Odd episodes bang-bang: every joint at a bound, the hardest in-bound actions.
        for (int i = 0; i < 6; ++i) {
          const double u = policy.NextDouble();
          action[i] = episode % 2 ? (u < 0.5 ? -1 : 1) : -1 + 2 * u;
        }
        const double reward = cheetah.PerformAction(action);
        ASSERT_TRUE(std::isfinite(reward)) << "seed " << seed << " episode " << episode << " t " << t;
        ASSERT_FALSE(cheetah.CurrentState().IsTerminal()) << "seed " << seed << " episode " << episode << " t " << t;
        for (int j = 0; j < kJoints; ++j) {
          const double y = cheetah.walker().chain().joints[j].x.y;
          lowest = std::min(lowest, y);
          ASSERT_GE(y, -kGroundSlack) << "joint " << j << ", seed " << seed << " episode " << episode << " t " << t;
          // Below y = 0 only while pinned (standing) or already on its way up: never sinking.
          if (y < 0 && !cheetah.walker().Snapshot(j).standing) {
            ASSERT_GE(cheetah.walker().chain().joints[j].v.y, 0)
                << "joint " << j << " sinks, seed " << seed << " episode " << episode << " t " << t;
          }
        }
      }
    }
    EXPECT_EQ(cheetah.Reported().Find("solver_give_ups")->read().value(), 0) << "seed " << seed;
  }
  EXPECT_EQ(steps, testing::UnderSanitizers(5) * 20'000);
  std::printf("lowest joint over %ld random steps: y = %.3g m\n", steps, lowest);
}

// The default control clips u = PD + a, not a: any a >= 2 saturates every joint (|PD| < 1), so 2
// and 50 move the body identically and 50 costs tau_penalty * 48 more per joint (6 joints, the
// substeps' shares summing to one step).
TEST(HalfCheetahTest, OutOfBoundActionsAreClippedAndPenalised) {
  HalfCheetah inside, outside;
  const double reward_inside = inside.PerformAction(Constant(2));
  const double reward_outside = outside.PerformAction(Constant(50));
  EXPECT_EQ(inside.CurrentState(), outside.CurrentState());
  EXPECT_NEAR(reward_inside - reward_outside, 0.05 * 48 * 6, 1e-9);

  HalfCheetah direct_inside, direct_outside;
  Set(direct_inside, "control_type", "direct");
  Set(direct_outside, "control_type", "direct");
  const double direct_reward_inside = direct_inside.PerformAction(Constant(-1));
  const double direct_reward_outside = direct_outside.PerformAction(Constant(-3));
  EXPECT_EQ(direct_inside.CurrentState(), direct_outside.CurrentState());
  EXPECT_NEAR(direct_reward_inside - direct_reward_outside, 0.05 * 2 * 6, 1e-9);
}

TEST(HalfCheetahTest, RefusesNonFiniteAndMisSizedActions) {
  HalfCheetah cheetah;
  Action<double> action = Constant(0);
  action[3] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(cheetah.PerformAction(action), std::invalid_argument);
  action[3] = std::numeric_limits<double>::infinity();
  EXPECT_THROW(cheetah.PerformAction(action), std::invalid_argument);
  EXPECT_THROW(cheetah.PerformAction(Action<double>(5)), std::invalid_argument);
}

// dotRL's proportional_derivative read past its nominal arcs (§8 #15) and never ran; fixed, it
// holds the body up at the nominal arcs with a zero action and moves the arcs with a non-zero one.
TEST(HalfCheetahTest, ProportionalDerivativeControlRunsAndFollowsTheAction) {
  HalfCheetah still, bent;
  Set(still, "control_type", "proportional_derivative");
  Set(bent, "control_type", "proportional_derivative");
  for (int t = 0; t < 200; ++t) {
    still.PerformAction(Constant(0));
    bent.PerformAction(Constant(0.8));
    ASSERT_FALSE(still.CurrentState().IsTerminal());
    ASSERT_FALSE(bent.CurrentState().IsTerminal());
  }
  double differing = 0;
  for (int i = 13; i < 31; ++i) differing = std::max(differing, std::abs(still.CurrentState()[i] - bent.CurrentState()[i]));
  EXPECT_GT(differing, 0.05);  // some link direction differs visibly
}

TEST(HalfCheetahTest, PublishesVelocityDistanceAndHeight) {
  HalfCheetah cheetah;
  const auto& reported = cheetah.Reported();
  ASSERT_NE(reported.Find("forward_velocity"), nullptr);
  ASSERT_NE(reported.Find("distance_travelled"), nullptr);
  ASSERT_NE(reported.Find("body_height"), nullptr);
  EXPECT_NEAR(reported.Find("body_height")->read().value(), 0.7, 1e-12);  // s0[3] of the trace
  double travelled = 0;
  for (int t = 1; t <= 200; ++t) {
    cheetah.PerformAction(SineAction(t));
    const auto& chain = cheetah.walker().chain();
    EXPECT_EQ(reported.Find("forward_velocity")->read().value(), cheetah.CurrentState()[4]);
    EXPECT_EQ(reported.Find("body_height")->read().value(), cheetah.CurrentState()[3]);
    EXPECT_NEAR(0.5 * (chain.joints[3].x.y + chain.joints[4].x.y), cheetah.CurrentState()[3], 1e-12);
    // Integrating the speed over the step approximates the distance's increment.
    travelled += cheetah.CurrentState()[4] * 0.02;
  }
  const double distance = reported.Find("distance_travelled")->read().value();
  EXPECT_NE(distance, 0);
  EXPECT_NEAR(distance, travelled, 0.25 * std::abs(travelled) + 0.05);
}

// The traced gait runs 7.3 m in 3000 steps: past x = 6 the body is moved back 5 m (dotRL's), and
// distance_travelled goes on smoothly across the shift.
TEST(HalfCheetahTest, WrapsTheBodyBackAndKeepsCountingTheDistance) {
  HalfCheetah cheetah;
  double previous_distance = 0;
  int shifts = 0;
  for (int t = 1; t <= 3000; ++t) {
    const double hip_before = cheetah.walker().chain().joints[4].x.x;
    cheetah.PerformAction(SineAction(t));
    const double hip = cheetah.walker().chain().joints[4].x.x;
    ASSERT_LE(hip, HalfCheetah::kWrapX) << "t=" << t;
    if (hip < hip_before - 4) ++shifts;
    const double distance = cheetah.DistanceTravelled();
    ASSERT_LT(std::abs(distance - previous_distance), 0.2) << "t=" << t;  // at most 10 m/s
    previous_distance = distance;
  }
  EXPECT_EQ(shifts, 1);
  EXPECT_GT(previous_distance, 6);
}

// Torques 200 times the default tear the body apart: the state blows up and ends the episode, and
// the reward is the crush penalty, not dotRL's NaN.
TEST(HalfCheetahTest, ABlownUpStateIsTerminalWithAFiniteCrushPenalty) {
  HalfCheetah cheetah;
  Set(cheetah, "control_type", "direct");
  Set(cheetah, "max_tau", "10000");
  SeededRng policy(1, "agent");
  Action<double> action(6);
  int t = 0;
  double reward = 0;
  while (!cheetah.CurrentState().IsTerminal() && t < 1000) {
    for (int i = 0; i < 6; ++i) action[i] = -1 + 2 * policy.NextDouble();
    reward = cheetah.PerformAction(action);
    ++t;
    if (!cheetah.CurrentState().IsTerminal()) {
      ASSERT_TRUE(std::isfinite(reward)) << "t=" << t;
    }
  }
  ASSERT_TRUE(cheetah.CurrentState().IsTerminal()) << "the body held together for 1000 steps";
  EXPECT_TRUE(std::isfinite(reward));
  EXPECT_EQ(reward, -3.0);  // the default crush_penalty alone: this state is NaN
}

TEST(HalfCheetahTest, DescriptionHasBoundsForEveryDimension) {
  const HalfCheetah cheetah;
  const auto description = cheetah.Description();
  ASSERT_EQ(description.state.Dimensionality(), 31u);
  ASSERT_EQ(description.action.Dimensionality(), 6u);
  for (std::size_t i = 0; i < 31; ++i) {
    const auto& d = description.state.dimensions[i];
    ASSERT_TRUE(d.min && d.max && d.average && d.standard_deviation) << i;
    EXPECT_LE(*d.min, cheetah.CurrentState()[i]) << i;
    EXPECT_GE(*d.max, cheetah.CurrentState()[i]) << i;
  }
  for (const auto& d : description.action.dimensions) {
    EXPECT_EQ(d.min, -1.0);
    EXPECT_EQ(d.max, 1.0);
  }
  EXPECT_EQ(description.discount, 0.9);
}

}  // namespace
}  // namespace rlbridge
