// An environment that fails on its first step as its `fault` parameter says: 0 never, 1 by throwing,
// 2 by a segmentation fault, 3 by abort(). A sweep over env.fault shows that a run that throws or
// dies of a signal ends only itself.
#include <csignal>
#include <cstdlib>
#include <stdexcept>

#include "core/plugin.h"
#include "core/registry.h"

namespace rlbridge::testing {

class FaultyEnvironment final : public Environment<int, int> {
 public:
  FaultyEnvironment() { Observe(); }
  EnvironmentDescription<int, int> Description() const override {
    return {.state = {{{.min = 0, .max = 2}}}, .action = {{{.min = 0, .max = 1}}}, .reward = {.min = -1, .max = -1},
            .discount = 1};
  }
  void StartEpisode() override {
    position_ = 0;
    Observe();
  }
  double PerformAction(const Action<int>& /*action*/) override {
    if (fault_ == 1) throw std::runtime_error("faulty: thrown as asked (fault=1)");
    if (fault_ == 2) std::raise(SIGSEGV);
    if (fault_ == 3) std::abort();
    ++position_;
    Observe();
    return -1;
  }

 private:
  void Observe() {
    current_state_.SetSingleValue(position_);
    current_state_.SetTerminal(position_ == 2);
  }
  Parameter<int> fault_{this, "fault", 0, {0, 3}, "0 none, 1 throw, 2 SIGSEGV, 3 abort() on the first step",
                        Changeable::kBeforeStart};
  int position_ = 0;
};

}  // namespace rlbridge::testing

RLBRIDGE_PLUGIN();
RLBRIDGE_REGISTER_ENVIRONMENT(rlbridge::testing::FaultyEnvironment, "faulty", "fails on its first step as asked");
