// Served components must not allocate per step once warm: a counting global operator new around
// warm agent_start/agent_step/agent_end and env_start/env_step calls. Its own binary because it
// replaces operator new.
#include <gtest/gtest.h>

#include "proxies/serve_agent.h"
#include "proxies/serve_environment.h"
#include "tests/support/counting_allocator.h"


namespace rlbridge::proxies {
namespace {

TEST(ServeAllocation, WarmServedGridAndQLearningStepWithoutAllocating) {
  auto grid = MakeServedEnvironment({.name = "grid", .parameters = {{"grid_type", "cichosz-phd"}}});
  AgentServer agent({.name = "q-learning"});
  const std::string spec = grid->EnvInit();
  agent.AgentInit(spec);

  wire::AbstractType observation, action;  // what the socket loop's decoders would hold
  auto copy = [](const wire::AbstractTypeView& from, wire::AbstractType& to) {
    to.ints.assign(from.ints.begin(), from.ints.end());
    to.doubles.assign(from.doubles.begin(), from.doubles.end());
  };
  auto run_episodes = [&](int episodes) {
    for (int e = 0; e < episodes; ++e) {
      copy(grid->EnvStart(), observation);
      copy(agent.AgentStart(observation), action);
      for (int step = 0; step < 2000; ++step) {
        const client::EnvStepOutcome outcome = grid->EnvStep(action);
        copy(outcome.observation, observation);
        if (outcome.terminal == 1) {
          agent.AgentEnd(outcome.reward);
          break;
        }
        copy(agent.AgentStep(outcome.reward, observation), action);
      }
    }
  };
  run_episodes(2);  // warm: every buffer has reached its size
  long allocations = 0;
  {
    rlbridge::testing::CountAllocations window;
    run_episodes(5);
    allocations = window.Count();
  }
  EXPECT_EQ(allocations, 0);
}

}  // namespace
}  // namespace rlbridge::proxies
