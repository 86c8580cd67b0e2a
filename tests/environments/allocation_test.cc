// Zero heap allocations per PerformAction (and per StartEpisode) for every environment here, with
// each integrator and observation mode. Its own binary: counting_allocator.h replaces the global
// operator new.
#include <gtest/gtest.h>

#include <array>
#include <string>
#include <utility>
#include <vector>

#include "environments/acrobot.h"
#include "environments/cart_pole_swing_up.h"
#include "environments/mountain_car.h"
#include "environments/robot_weightlifting.h"
#include "tests/core/scripted_rng.h"
#include "tests/support/counting_allocator.h"

namespace rlbridge {
namespace {

using Settings = std::vector<std::pair<std::string, std::string>>;

void Apply(Component& env, const Settings& settings) {
  for (const auto& [name, value] : settings) env.Parameters().Resolve(name, "test").SetText(value);
  env.ParametersChanged();
}

// Warm steps (one episode start, then `actions` in turn), then 1000 counted steps, restarting the
// episode whenever it ends.
template <class Env, class A>
long AllocationsOverWarmSteps(const Settings& settings, const std::vector<Action<A>>& actions) {
  Env env;
  Apply(env, settings);
  testing::GoldenRatioRng rng;
  env.BindRng(rng);
  env.StartEpisode();
  for (const auto& action : actions) env.PerformAction(action);
  testing::CountAllocations counting;
  for (int t = 0; t < 1000; ++t) {
    env.PerformAction(actions[t % actions.size()]);
    if (env.CurrentState().IsTerminal() || t % 100 == 99) env.StartEpisode();
  }
  return counting.Count();
}

const std::vector<Action<int>> kFour = {Action<int>{0}, Action<int>{3}, Action<int>{1}, Action<int>{2}};
const std::vector<Action<int>> kThree = {Action<int>{0}, Action<int>{2}, Action<int>{1}};
const std::vector<Action<int>> kTwo = {Action<int>{0}, Action<int>{1}};
const std::vector<Action<double>> kTorques = {Action<double>{50, -50, 2}, Action<double>{0, 0, 0},
                                              Action<double>{-70, 10, 80}};

TEST(EnvironmentAllocation, CartPoleSwingUpStepsAllocateNothing) {
  EXPECT_EQ(AllocationsOverWarmSteps<CartPoleSwingUp>({}, kFour), 0);
  EXPECT_EQ(AllocationsOverWarmSteps<CartPoleSwingUp>({{"integrator", "dotrl"}}, kFour), 0);
}

TEST(EnvironmentAllocation, AcrobotStepsAllocateNothing) {
  EXPECT_EQ(AllocationsOverWarmSteps<Acrobot>({}, kTwo), 0);
  EXPECT_EQ(AllocationsOverWarmSteps<Acrobot>(
                {{"integrator", "dotrl"}, {"reward", "dotrl"}, {"start_velocities", "carried"}}, kTwo),
            0);
}

TEST(EnvironmentAllocation, MountainCarStepsAllocateNothing) {
  EXPECT_EQ(AllocationsOverWarmSteps<MountainCar>({}, kThree), 0);
  EXPECT_EQ(AllocationsOverWarmSteps<MountainCar>(
                {{"observation", "squared-velocity"}, {"start_observation", "stale"}}, kThree),
            0);
}

TEST(EnvironmentAllocation, RobotWeightliftingStepsAllocateNothing) {
  EXPECT_EQ(AllocationsOverWarmSteps<RobotWeightlifting>({}, kTorques), 0);
  EXPECT_EQ(AllocationsOverWarmSteps<RobotWeightlifting>({{"integrator", "dotrl"}, {"max_tau", "1"}}, kTorques), 0);
}

}  // namespace
}  // namespace rlbridge
