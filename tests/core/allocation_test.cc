// The loop must not allocate per step: a counting global operator new around warm steps of
// Grid + Q-learning. Lives in its own test binary because it replaces operator new.
#include <gtest/gtest.h>

#include <cstdlib>
#include <memory>
#include <vector>
#include <new>

#include "core/experiment_runner.h"

namespace {
bool counting = false;
long allocations = 0;
}  // namespace

// These replace the global operators, so free() does match the malloc() in operator new; GCC's
// -Wmismatched-new-delete cannot see that once std::allocator's calls are inlined.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void* operator new(std::size_t size) {
  if (counting) ++allocations;
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
#pragma GCC diagnostic pop

namespace rlbridge {
namespace {

// Counts allocations between warm-up step `from` and step `to` (episode boundaries included).
class AllocationWindow final : public ExperimentObserver {
 public:
  AllocationWindow(const ReportedValues& values, long from, long to)
      : total_steps_(values.Find("total_steps")), from_(from), to_(to) {}
  void StepDone() override {
    const long step = static_cast<long>(*total_steps_->read());
    if (step == from_) allocations = 0, counting = true;
    if (step == to_) counting = false;
  }

 private:
  const ReportedValue* total_steps_;
  long from_, to_;
};

long AllocationsInWarmSteps(const char* agent, const char* presentation_steps) {
  auto experiment = MakeExperiment(agent, "grid",
                                   {.seed = 9,
                                    .parameters = {{"experiment.episodes", "0"},
                                                   {"experiment.total_steps", "12000"},
                                                   {"experiment.presentation_steps", presentation_steps}}});
  AllocationWindow window(*experiment->Source("experiment"), 1000, 11000);
  ExperimentObserver* observers[] = {&window};
  RunResult result = experiment->Run(observers);
  counting = false;
  EXPECT_EQ(result.total_steps, 12000);
  return allocations;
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
  counting = true;
  allocations = 0;
  escaped = std::make_unique<std::vector<int>>(100);
  counting = false;
  EXPECT_EQ(allocations, 2);  // the vector object and its storage
  escaped.reset();
}

}  // namespace
}  // namespace rlbridge
