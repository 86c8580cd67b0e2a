// The proxies must not allocate per step once warm (RemotePeer's reused frame buffer, one reply slot
// per request kind, the encoder's grown buffer): a counting global operator new around warm steps,
// episode boundaries included. Only the loop thread is counted; the scripted remote on its own
// thread may allocate as it likes. Own test binary because it replaces operator new.
#include <cstdlib>
#include <memory>
#include <new>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/experiment.h"
#include "proxies/rlglue_agent.h"
#include "proxies/rlglue_environment.h"
#include "tests/proxies/proxy_test_components.h"
#include "tests/proxies/remote_scripts.h"
#include "tests/proxies/scripted_remote.h"
#include "tests/support/allocation_window.h"
#include "tests/support/counting_allocator.h"

namespace rlbridge::proxies {
namespace {

using testing::Corridor;
using rlbridge::testing::AllocationWindow;
using rlbridge::testing::Threads;

// A native agent that allocates nothing: always action 1.
class StepRight final : public Agent<int, int> {
 public:
  StepRight() { action_.SetSingleValue(1); }
  void ExperimentStarted(const EnvironmentDescription<int, int>&) override {}
  const Action<int>& GetActionWhenLearning(const State<int>&) override { return action_; }
  const Action<int>& GetActionWhenNotLearning(const State<int>&) override { return action_; }

 private:
  Action<int> action_;
};

const std::vector<std::pair<std::string, std::string>> kParameters = {
    {"experiment.episodes", "0"}, {"experiment.total_steps", "3000"}, {"experiment.steps_per_episode", "40"}};

TEST(RLGlueAllocationTest, AgentProxyDoesNotAllocateInWarmSteps) {
  auto proxy = std::make_unique<RLGlueAgent<int, int>>();
  proxy->Parameters().Find("port")->SetText("0");
  const std::uint16_t port = proxy->Listen();
  // Corridor of 25: episodes end terminally (kAgentEnd) and by the 40-step limit (cut off).
  Experiment<int, int> experiment(std::move(proxy), std::make_unique<Corridor<int, int>>(25),
                                  ExperimentConfig{.seed = 3, .parameters = kParameters});
  std::vector<std::string> lines;
  std::string task_spec;
  testing::ScriptedAgent remote(port, wire::Role::kAgent,
                                [&](testing::ScriptedAgent& r) { testing::ServeAsAgent<int>(r, lines, task_spec); });
  AllocationWindow window(*experiment.Source("experiment"), 500, 2500, Threads::kThisOne);
  ExperimentObserver* observers[] = {&window};

  const RunResult result = experiment.Run(observers);
  remote.Join();

  ASSERT_EQ(result.outcome, RunResult::Outcome::kCompleted) << result.error;
  EXPECT_EQ(window.Count(), 0);
}

TEST(RLGlueAllocationTest, EnvironmentProxyDoesNotAllocateInWarmSteps) {
  auto proxy = std::make_unique<RLGlueEnvironment<int, int>>();
  proxy->Parameters().Find("port")->SetText("0");
  const std::uint16_t port = proxy->Listen();
  Experiment<int, int> experiment(std::make_unique<StepRight>(), std::move(proxy),
                                  ExperimentConfig{.seed = 3, .parameters = kParameters});
  testing::EnvironmentScriptOptions script{
      .task_spec = "VERSION RL-Glue-3.0 PROBLEMTYPE episodic DISCOUNTFACTOR 1 OBSERVATIONS INTS (0 25) CHARCOUNT 1 "
                   "ACTIONS INTS (0 1) REWARDS (-1 -1)",
      .length = 25,
      .observe = [](int position) {
        wire::AbstractType observation;
        observation.ints = {position};
        observation.chars = "c";
        return observation;
      }};
  std::vector<std::string> lines;
  testing::ScriptedEnvironment remote(
      port, wire::Role::kEnvironment, [&](testing::ScriptedEnvironment& r) { testing::ServeAsEnvironment(r, lines, script); });
  AllocationWindow window(*experiment.Source("experiment"), 500, 2500, Threads::kThisOne);
  ExperimentObserver* observers[] = {&window};

  const RunResult result = experiment.Run(observers);
  remote.Join();

  ASSERT_EQ(result.outcome, RunResult::Outcome::kCompleted) << result.error;
  EXPECT_EQ(window.Count(), 0);
}

}  // namespace
}  // namespace rlbridge::proxies
