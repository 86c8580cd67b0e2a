// A warm PerformAction allocates nothing, for each of Kimura's robot, the continuous labyrinth and
// the triple inverted pendulum (episode restarts included). Own binary: it counts every operator new.
#include <gtest/gtest.h>

#include "core/rng.h"
#include "environments/continuous_labyrinth.h"
#include "environments/kimura_robot.h"
#include "environments/triple_inverted_pendulum.h"
#include "tests/support/counting_allocator.h"

namespace rlbridge {
namespace {

// `draw(policy)` gives the next action's value; it is written into one reused action.
template <class Env, class Draw>
long AllocationsInWarmSteps(Env& environment, Draw draw) {
  SeededRng rng(5, "environment"), policy(5, "agent");
  environment.BindRng(rng);
  Action<decltype(draw(policy))> action{draw(policy)};
  environment.StartEpisode();
  for (int t = 0; t < 100; ++t) environment.PerformAction(action);  // warm: buffers sized
  testing::CountAllocations counting;
  for (int t = 0; t < 10000; ++t) {
    if (environment.CurrentState().IsTerminal() || t % 200 == 0) environment.StartEpisode();
    action[0] = draw(policy);
    environment.PerformAction(action);
  }
  return counting.Count();
}

auto RandomInt = [](Rng& policy) { return policy.NextInt(4); };

TEST(EnvironmentsBAllocation, KimurasRobotStepAllocatesNothing) {
  KimurasRobot robot;
  EXPECT_EQ(AllocationsInWarmSteps(robot, RandomInt), 0);
}

TEST(EnvironmentsBAllocation, ContinuousLabyrinthStepAllocatesNothing) {
  ContinuousLabyrinth labyrinth;
  EXPECT_EQ(AllocationsInWarmSteps(labyrinth, RandomInt), 0);
}

TEST(EnvironmentsBAllocation, TripleInvertedPendulumStepAllocatesNothing) {
  TripleInvertedPendulum pendulum;
  EXPECT_EQ(AllocationsInWarmSteps(pendulum, [](Rng& policy) { return -30 + 60 * policy.NextDouble(); }),
            0);
}

}  // namespace
}  // namespace rlbridge
