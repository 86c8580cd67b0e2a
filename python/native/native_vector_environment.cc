#include "python/native/native_vector_environment.h"

#include <algorithm>
#include <stdexcept>

namespace rlbridge::python {

NativeVectorEnvironment::NativeVectorEnvironment(const std::string& name,
                                                 const std::map<std::string, std::string>& parameters,
                                                 int num_envs, std::int64_t max_episode_steps, int threads)
    : max_episode_steps_(max_episode_steps) {
  if (threads < 1 || threads > 256) throw std::invalid_argument("num_threads " + std::to_string(threads) + " is outside [1, 256]");
  if (num_envs < 1 || num_envs > 65536)
    throw std::invalid_argument("num_envs " + std::to_string(num_envs) + " is outside [1, 65536]");
  if (max_episode_steps < 0)
    throw std::invalid_argument("max_episode_steps " + std::to_string(max_episode_steps) + " is negative");
  for (int i = 0; i < num_envs; ++i) environments_.push_back(NativeEnvironment::Make(name, parameters));
  const std::size_t n = environments_.size();
  const std::size_t cells = n * Spaces().observation.size();
  if (IntObservations())
    int_observations_.assign(cells, 0);
  else
    double_observations_.assign(cells, 0);
  rewards_.assign(n, 0);
  terminated_ = std::make_unique<bool[]>(n);
  truncated_ = std::make_unique<bool[]>(n);
  episode_steps_.assign(n, 0);
  needs_reset_.assign(n, 1);
  for (const ReportedValue& value : environments_.front()->Environment().Reported().All())
    reported_names_.push_back(value.name);
  reported_values_.assign(reported_names_.size() * n, 0);
  reported_present_ = std::make_unique<bool[]>(reported_names_.size() * n);
  threads = std::min<int>(threads, num_envs);
  if (threads > 1)
    pool_ = std::make_unique<StepPool>(threads, [this, threads](int slice) {
      const std::size_t count = environments_.size();
      StepRange(count * static_cast<std::size_t>(slice) / threads, count * static_cast<std::size_t>(slice + 1) / threads);
    });
}

const void* NativeVectorEnvironment::ActionRow(std::size_t i) const {
  const std::size_t action_size = Spaces().action.size();
  if (IntActions()) return static_cast<const std::int64_t*>(actions_) + i * action_size;
  return static_cast<const double*>(actions_) + i * action_size;
}

void* NativeVectorEnvironment::ObservationRow(std::size_t i) {
  const std::size_t offset = i * Spaces().observation.size();
  return IntObservations() ? static_cast<void*>(int_observations_.data() + offset) : double_observations_.data() + offset;
}

void NativeVectorEnvironment::Reset(const std::vector<std::optional<std::uint64_t>>& seeds, std::uint64_t fallback) {
  if (seeds.size() != environments_.size())
    throw std::invalid_argument(std::to_string(seeds.size()) + " seeds for " + std::to_string(environments_.size()) +
                                " environments");
  for (std::size_t i = 0; i < environments_.size(); ++i) {
    if (seeds[i])
      environments_[i]->Seed(*seeds[i]);
    else if (!environments_[i]->Seeded())
      environments_[i]->Seed(fallback + i);
    environments_[i]->Reset(ObservationRow(i));
    rewards_[i] = 0;
    terminated_[i] = truncated_[i] = false;
    episode_steps_[i] = 0;
    needs_reset_[i] = 0;
    ReadReported(i);
  }
}

void NativeVectorEnvironment::ReadReported(std::size_t i) {
  const std::size_t n = environments_.size();
  const auto& values = environments_[i]->Environment().Reported().All();
  for (std::size_t j = 0; j < reported_names_.size(); ++j) {
    const std::optional<double> value = values[j].read();
    reported_values_[j * n + i] = value.value_or(0);
    reported_present_[j * n + i] = value.has_value();
  }
}

bool NativeVectorEnvironment::AllReported() const {
  const std::size_t cells = reported_names_.size() * environments_.size();
  return std::all_of(reported_present_.get(), reported_present_.get() + cells, [](bool present) { return present; });
}

bool NativeVectorEnvironment::Step(const void* actions) {
  actions_ = actions;
  for (std::size_t i = 0; i < environments_.size(); ++i)
    if (!needs_reset_[i]) environments_[i]->CheckAction(ActionRow(i));
  if (pool_)
    pool_->Run();
  else
    StepRange(0, environments_.size());
  return AllReported();
}

void NativeVectorEnvironment::StepRange(std::size_t begin, std::size_t end) {
  for (std::size_t i = begin; i < end; ++i) {
    NativeEnvironment& environment = *environments_[i];
    if (needs_reset_[i]) {
      environment.Reset(ObservationRow(i));
      rewards_[i] = 0;
      terminated_[i] = truncated_[i] = false;
      episode_steps_[i] = 0;
      needs_reset_[i] = 0;
      ReadReported(i);
      continue;
    }
    bool terminal = false;
    rewards_[i] = environment.Step(ActionRow(i), ObservationRow(i), terminal);
    ++episode_steps_[i];
    terminated_[i] = terminal;
    truncated_[i] = max_episode_steps_ > 0 && episode_steps_[i] >= max_episode_steps_;
    needs_reset_[i] = terminated_[i] || truncated_[i];
    ReadReported(i);
  }
}

}  // namespace rlbridge::python
