// An environment and an agent whose every number follows from the step count and the previous
// action, so two runs of the same plan produce the same bytes: what lets a test compare a
// session run alongside faults or other sessions with the same session run alone.
#pragma once

#include <cstdint>
#include <string>

#include "codec/client/agent_client.h"
#include "codec/client/environment_client.h"

namespace rlbridge::testing {

struct ComponentShape {
  int observation_ints = 5;
  int observation_doubles = 5;
  int episode_length = 7;  // env steps until terminal; 0 = never terminal
  int salt = 0;            // varies the numbers between sessions, so a mixed-up reply shows
};

// Observation at step t: ints[i] = salt + t + i + last action int, doubles[i] = 0.25 * (t + i) +
// last action double. Reward = t + 0.5 * action int. Terminal at t = episode_length.
class CountingEnvironment final : public client::EnvironmentHandler {
 public:
  explicit CountingEnvironment(ComponentShape shape);
  std::string EnvInit() override;
  wire::AbstractTypeView EnvStart() override;
  client::EnvStepOutcome EnvStep(const wire::AbstractType& action) override;
  std::string EnvMessage(std::string_view text) override;
  std::int64_t steps_served() const { return steps_served_; }

 private:
  void Fill(int action_int, double action_double);
  ComponentShape shape_;
  wire::AbstractType observation_;
  int t_ = 0;
  std::int64_t steps_served_ = 0;
};

// Action: ints = [sum of observation ints mod 4], doubles = [first observation double / 2].
class ParityAgent final : public client::AgentHandler {
 public:
  void AgentInit(std::string_view task_spec) override { task_spec_ = task_spec; }
  wire::AbstractTypeView AgentStart(const wire::AbstractType& observation) override;
  wire::AbstractTypeView AgentStep(double reward, const wire::AbstractType& observation) override;
  void AgentEnd(double reward) override { rewards_seen_ += reward; }
  std::string AgentMessage(std::string_view text) override;
  std::int64_t steps_served() const { return steps_served_; }

 private:
  wire::AbstractTypeView Act(const wire::AbstractType& observation);
  std::string task_spec_;
  wire::AbstractType action_{.ints = {0}, .doubles = {0.0}, .chars = {}};
  double rewards_seen_ = 0;
  std::int64_t steps_served_ = 0;
};

}  // namespace rlbridge::testing
