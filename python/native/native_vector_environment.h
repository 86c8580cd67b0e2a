// N environments of one name stepped together in C++, for Gymnasium's VectorEnv
// (python/rlbridge/vector.py). Every output lives in buffers allocated once here, which Python
// sees as NumPy arrays without copies; Step allocates nothing. Autoreset is Gymnasium 1.x's
// NEXT_STEP mode: the step after a sub-environment ended resets it instead of acting, returning
// its first observation with reward 0 and neither flag set. The reported values (the single
// environment's info) are read into buffers too after every step, for the vector env's infos.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "python/native/native_environment.h"
#include "python/native/step_pool.h"

namespace rlbridge::python {

class NativeVectorEnvironment {
 public:
  // max_episode_steps: an episode that reaches it ends as truncated (Gymnasium's TimeLimit); 0: no limit.
  // threads: how many threads step slices of the environments (1: the caller's alone).
  NativeVectorEnvironment(const std::string& name, const std::map<std::string, std::string>& parameters,
                          int num_envs, std::int64_t max_episode_steps, int threads = 1);
  int Threads() const { return pool_ ? pool_->Threads() : 1; }

  int NumEnvs() const { return static_cast<int>(environments_.size()); }
  const NativeSpaces& Spaces() const { return environments_.front()->Spaces(); }
  NativeEnvironment& At(int i) { return *environments_.at(static_cast<std::size_t>(i)); }
  bool IntObservations() const { return Spaces().problem_type.state == ElementType::kInt; }
  bool IntActions() const { return Spaces().problem_type.action == ElementType::kInt; }

  // Reseeds sub-environment i with seeds[i] where given (unseeded ones get one from `fallback`'s
  // stream on first use), then starts every episode.
  void Reset(const std::vector<std::optional<std::uint64_t>>& seeds, std::uint64_t fallback);
  // actions: NumEnvs() x action dimensions, int64 or double as the problem type says, checked first
  // (one bad action steps nothing). Returns whether every sub-environment has every reported value
  // (the common case, which lets Python hand out the same info arrays without looking at the masks).
  bool Step(const void* actions);

  // The output buffers, row i for sub-environment i.
  void* Observations() { return IntObservations() ? static_cast<void*>(int_observations_.data()) : double_observations_.data(); }
  double* Rewards() { return rewards_.data(); }
  bool* Terminated() { return terminated_.get(); }
  bool* Truncated() { return truncated_.get(); }
  // The reported values' names (the first environment's; every one is the same component), and
  // ReportedNames().size() x NumEnvs() buffers: row j holds value j of every sub-environment (0
  // where it has none) and whether it has one, so each row is one contiguous info array.
  const std::vector<std::string>& ReportedNames() const { return reported_names_; }
  double* ReportedValues() { return reported_values_.data(); }
  bool* ReportedPresent() { return reported_present_.get(); }

 private:
  void* ObservationRow(std::size_t i);
  const void* ActionRow(std::size_t i) const;
  void StepRange(std::size_t begin, std::size_t end);
  void ReadReported(std::size_t i);
  bool AllReported() const;

  std::vector<std::unique_ptr<NativeEnvironment>> environments_;
  std::int64_t max_episode_steps_;
  std::vector<std::int64_t> int_observations_;
  std::vector<double> double_observations_;
  std::vector<double> rewards_;
  std::unique_ptr<bool[]> terminated_, truncated_;  // std::vector<bool> has no bool* storage
  std::vector<std::int64_t> episode_steps_;
  std::vector<char> needs_reset_;
  std::vector<std::string> reported_names_;
  std::vector<double> reported_values_;
  std::unique_ptr<bool[]> reported_present_;
  const void* actions_ = nullptr;  // the current Step's, read by every slice
  std::unique_ptr<StepPool> pool_;
};

}  // namespace rlbridge::python
