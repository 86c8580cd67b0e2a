// One registered agent behind a problem-type-free face, for a Python loop (rlbridge.Agent): the
// paper's calls on flat int64 (int elements) or double buffers, every observation and action that
// Python hands in checked against the description first, so bad input raises instead of reaching
// an agent that would index a table with it.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/component.h"
#include "core/rng.h"
#include "python/native/native_environment.h"

namespace rlbridge::python {

// What Python's spaces say (rlbridge/spaces.py description_from): an environment's spaces, and
// what a neural agent normalises unbounded elements by.
struct DescriptionOfSpaces : NativeSpaces {
  // (average, standard deviation) per observation element, or empty: unknown.
  std::vector<std::pair<double, double>> observation_stats;
};

// The registry's EnvironmentDescription of those bounds (int bounds must be whole numbers).
template <class S, class A>
EnvironmentDescription<S, A> DescriptionFrom(const DescriptionOfSpaces& spaces);

// The agent called `name` for that problem type; std::invalid_argument names the problem types it
// does exist for, or the closest name.
std::unique_ptr<Component> MakeAgentFor(const std::string& name, ProblemType problem_type);

// Applies `parameters` (path -> text) like `rlbridge run --agent.PATH VALUE`: ParameterError with
// the CLI's message ("agent.alpha: ...").
void ApplyAgentParameters(Component& agent, const std::string& name,
                          const std::map<std::string, std::string>& parameters);

class NativeAgent {
 public:
  virtual ~NativeAgent() = default;

  // Builds the agent, applies parameters, binds the "agent" stream of master seed `seed` and calls
  // ExperimentStarted with the description (Python's Agent does so at construction).
  static std::unique_ptr<NativeAgent> Make(const std::string& name, const DescriptionOfSpaces& spaces,
                                           const std::map<std::string, std::string>& parameters, std::uint64_t seed);

  const std::string& Name() const { return name_; }
  const DescriptionOfSpaces& Spaces() const { return spaces_; }
  virtual Component& Agent() = 0;

  // Buffers hold Spaces().observation.size() / .action.size() elements of int64 or double; each
  // observation and action is checked (NaN, bounds of int elements) and throws std::invalid_argument.
  virtual void EpisodeStarted(const void* observation) = 0;
  virtual void GetActionWhenLearning(const void* observation, void* action) = 0;
  virtual void Learn(const void* observation, const void* action, double reward, const void* next_observation,
                     bool terminated) = 0;
  virtual void EpisodeEnded() = 0;
  virtual void ExperimentEnded() = 0;
  virtual void GetActionWhenNotLearning(const void* observation, void* action) = 0;

  std::vector<std::pair<std::string, std::optional<double>>> Reported();

 protected:
  NativeAgent(std::string name, DescriptionOfSpaces spaces, std::uint64_t seed)
      : name_(std::move(name)), spaces_(std::move(spaces)), rng_(seed, "agent") {}
  Rng& AgentRng() { return rng_; }

 private:
  std::string name_;
  DescriptionOfSpaces spaces_;
  SeededRng rng_;
};

}  // namespace rlbridge::python
