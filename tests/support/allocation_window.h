// An experiment observer that counts heap allocations between two warm steps of a run (episode
// boundaries and presentation included), with tests/support/counting_allocator.h — which the test's
// binary must include in exactly one source file.
//
//   AllocationWindow window(*experiment->Source("experiment"), 1000, 11000);
//   ExperimentObserver* observers[] = {&window};
//   experiment->Run(observers);
//   EXPECT_EQ(window.Count(), 0);
#pragma once

#include "core/experiment_observer.h"
#include "core/reported_values.h"
#include "tests/support/counting_allocator.h"

namespace rlbridge::testing {

class AllocationWindow final : public ExperimentObserver {
 public:
  // Counts from the end of step `from` to the end of step `to` (the experiment's total_steps);
  // Threads::kThisOne counts only the loop thread's allocations (a scripted remote peer's thread
  // may allocate as it likes).
  AllocationWindow(const ReportedValues& experiment, long from, long to, Threads threads = Threads::kAll)
      : total_steps_(experiment.Find("total_steps")), from_(from), to_(to), counting_(threads) {}
  void StepDone() override {
    const long step = static_cast<long>(*total_steps_->read());
    if (step == from_) counting_.Open();
    if (step == to_) counting_.Close();
  }
  long Count() { return counting_.Count(); }

 private:
  const ReportedValue* total_steps_;
  long from_, to_;
  CountingWindow counting_;
};

}  // namespace rlbridge::testing
