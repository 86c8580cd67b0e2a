// A native Environment<S, A> served to an RL-Glue core: the environment side of a session, as a
// client::EnvironmentHandler (codec/client/environment_client.h runs the socket loop).
//
//   env_init         Description() as a Task Spec 3.0 (description_taskspec.h), EXTRA "... rlbridge NAME"
//   env_start        StartEpisode(), then the current state
//   env_step(a)      PerformAction(a), then terminal flag (1/0), reward and the new state
//   env_cleanup      ExperimentEnded()
//   env_message      rlbridge/1 hello and seed (control_messages.h); anything else gets ""
//
// The observation of a terminal step carries the terminal state's values (as the reference C
// skeleton environment does), not dotRL's empty value: the experiment program may want to see it.
// The environment draws from SeededRng(seed, "environment"), the native experiment's stream name.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "codec/client/environment_client.h"
#include "core/component.h"
#include "proxies/served_component.h"

namespace rlbridge::proxies {

class ServedEnvironmentHandler : public client::EnvironmentHandler {
 public:
  virtual void Reseed(std::uint64_t seed) = 0;
};

template <class S, class A>
class ServedEnvironment final : public ServedEnvironmentHandler {
 public:
  ServedEnvironment(std::unique_ptr<Environment<S, A>> environment, std::string name, std::uint64_t seed);
  ~ServedEnvironment() override;

  std::string EnvInit() override;
  wire::AbstractTypeView EnvStart() override;
  client::EnvStepOutcome EnvStep(const wire::AbstractType& action) override;
  void EnvCleanup() override;
  std::string EnvMessage(std::string_view text) override;
  void Reseed(std::uint64_t seed) override;

  Environment<S, A>& environment() { return *environment_; }

 private:
  wire::AbstractTypeView StateView() const;

  std::unique_ptr<Environment<S, A>> environment_;
  std::string name_;
  std::unique_ptr<Rng> rng_;
  std::size_t action_dimensions_ = 0;
  Action<A> action_;  // reused for every step
};

// The environment by name, with its parameters and seed. Throws std::invalid_argument when the
// name is unknown, or registered for several problem types and none was given, or not for the one
// given; ParameterError for a bad parameter.
struct ServeEnvironmentOptions {
  std::string name = {};
  std::optional<ProblemType> problem_type = std::nullopt;
  ParameterValues parameters = {};  // paths relative to the environment
  std::uint64_t seed = 0;
};
std::unique_ptr<ServedEnvironmentHandler> MakeServedEnvironment(const ServeEnvironmentOptions& options);

// The problem type MakeServedEnvironment would use (same errors).
ProblemType ChooseEnvironmentProblemType(const ServeEnvironmentOptions& options);

extern template class ServedEnvironment<int, int>;
extern template class ServedEnvironment<double, int>;
extern template class ServedEnvironment<double, double>;

}  // namespace rlbridge::proxies
