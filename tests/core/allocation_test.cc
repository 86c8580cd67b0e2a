// The loop must not allocate per step: a counting global operator new around warm steps of
// Grid + Q-learning. Lives in its own test binary because it replaces operator new.
#include <gtest/gtest.h>

#include <memory>
#include <vector>

#include "core/experiment_runner.h"
#include "tests/support/allocation_window.h"
#include "tests/support/counting_allocator.h"

namespace rlbridge {
namespace {

using testing::AllocationWindow;

long AllocationsInWarmSteps(const char* agent, const char* presentation_steps) {
  auto experiment = MakeExperiment(agent, "grid",
                                   {.seed = 9,
                                    .parameters = {{"experiment.episodes", "0"},
                                                   {"experiment.total_steps", "12000"},
                                                   {"experiment.presentation_steps", presentation_steps}}});
  AllocationWindow window(*experiment->Source("experiment"), 1000, 11000);
  ExperimentObserver* observers[] = {&window};
  RunResult result = experiment->Run(observers);
  EXPECT_EQ(result.total_steps, 12000);
  return window.Count();
}

TEST(AllocationTest, WarmLoopStepsOfGridAndQLearningAllocateNothing) {
  EXPECT_EQ(AllocationsInWarmSteps("q-learning", "0"), 0);
}

TEST(AllocationTest, PolicyPresentationStepsAllocateNothingOnceWarm) {
  EXPECT_EQ(AllocationsInWarmSteps("random", "2"), 0);
}

// Kept alive in a global so the compiler cannot elide the allocations being counted.
std::unique_ptr<std::vector<int>> escaped;

TEST(AllocationTest, TheCounterSeesAllocations) {
  long count = 0;
  {
    testing::CountAllocations counting;
    escaped = std::make_unique<std::vector<int>>(100);
    count = counting.Count();
  }
  EXPECT_EQ(count, 2);  // the vector object and its storage
  escaped.reset();
}

}  // namespace
}  // namespace rlbridge
