// One registered environment behind a problem-type-free face, for Python: observations and actions
// cross as flat buffers of int64 (int elements) or double, the randomness is a SeededRng the caller
// reseeds, and every action is checked against the description before the environment sees it.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/component.h"
#include "core/rng.h"
#include "core/types.h"

namespace rlbridge::python {

// One dimension's bounds as doubles (unknown: nullopt); ints are exact in a double up to 2^53.
struct Bound {
  std::optional<double> min, max;
};

struct NativeSpaces {
  ProblemType problem_type;
  std::vector<Bound> observation;
  std::vector<Bound> action;
  Bound reward;
  double discount = 1;
};

class NativeEnvironment {
 public:
  virtual ~NativeEnvironment() = default;

  // Builds `name` from the registry and applies `parameters` (path -> text) the way `rlbridge run`
  // applies --env.PATH VALUE: throws ParameterError with the CLI's message ("environment.discount:
  // '2' is outside [0, 1]"), std::invalid_argument for an unknown name.
  static std::unique_ptr<NativeEnvironment> Make(const std::string& name,
                                                 const std::map<std::string, std::string>& parameters);

  const std::string& Name() const { return name_; }
  const NativeSpaces& Spaces() const { return spaces_; }
  virtual Component& Environment() = 0;

  // A fresh stream (the experiment's "environment" stream of master seed `seed`).
  void Seed(std::uint64_t seed);
  bool Seeded() const { return rng_ != nullptr; }

  // Starts an episode and writes the observation (int64 or double, per the problem type).
  virtual void Reset(void* observation) = 0;
  // Performs a checked action (int64 or double elements); writes the observation, returns the reward.
  virtual double Step(const void* action, void* observation, bool& terminal) = 0;
  // Throws std::invalid_argument naming the dimension if an action element is NaN or out of bounds.
  virtual void CheckAction(const void* action) const = 0;

  // The reported values now (nullopt: no value yet), in the environment's order.
  std::vector<std::pair<std::string, std::optional<double>>> Reported() const;

 protected:
  NativeEnvironment(std::string name, NativeSpaces spaces) : name_(std::move(name)), spaces_(std::move(spaces)) {}

 private:
  std::string name_;
  NativeSpaces spaces_;
  std::unique_ptr<Rng> rng_;
};

}  // namespace rlbridge::python
