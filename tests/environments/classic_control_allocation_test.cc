// Zero heap allocations per PerformAction and StartEpisode for the Gymnasium classic-control five,
// seeded from the experiment's stream and from NumPy's generator. Its own binary:
// counting_allocator.h replaces the global operator new.
#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "environments/classic_acrobot.h"
#include "environments/classic_cart_pole.h"
#include "environments/classic_mountain_car.h"
#include "environments/classic_mountain_car_continuous.h"
#include "environments/classic_pendulum.h"
#include "tests/core/scripted_rng.h"
#include "tests/support/counting_allocator.h"

namespace rlbridge {
namespace {

// One episode start and a warm step, then 1000 counted steps, restarting whenever an episode ends
// or reaches 200 steps.
template <class Env, class A>
long AllocationsPerSteps(const std::vector<Action<A>>& actions, bool gymnasium_seeded) {
  Env env;
  testing::GoldenRatioRng rng;
  env.BindRng(rng);
  if (gymnasium_seeded) env.SeedLikeGymnasium(3);
  env.StartEpisode();
  env.PerformAction(actions[0]);
  testing::CountAllocations counting;
  for (int t = 0; t < 1000; ++t) {
    env.PerformAction(actions[t % actions.size()]);
    if (env.CurrentState().IsTerminal() || t % 200 == 199) env.StartEpisode();
  }
  return counting.Count();
}

const std::vector<Action<int>> kTwo = {Action<int>{0}, Action<int>{1}, Action<int>{1}};
const std::vector<Action<int>> kThree = {Action<int>{0}, Action<int>{2}, Action<int>{1}};
const std::vector<Action<double>> kForces = {Action<double>{-0.5}, Action<double>{1.5}, Action<double>{0.25}};

TEST(ClassicControlAllocation, StepsAndStartsAllocateNothing) {
  for (bool seeded : {false, true}) {
    EXPECT_EQ((AllocationsPerSteps<CartPoleV1>(kTwo, seeded)), 0);
    EXPECT_EQ((AllocationsPerSteps<MountainCarV0>(kThree, seeded)), 0);
    EXPECT_EQ((AllocationsPerSteps<MountainCarContinuousV0>(kForces, seeded)), 0);
    EXPECT_EQ((AllocationsPerSteps<AcrobotV1>(kThree, seeded)), 0);
    EXPECT_EQ((AllocationsPerSteps<PendulumV1>(kForces, seeded)), 0);
  }
}

}  // namespace
}  // namespace rlbridge
