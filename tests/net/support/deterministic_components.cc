#include "tests/net/support/deterministic_components.h"

#include <numeric>

namespace rlbridge::testing {

CountingEnvironment::CountingEnvironment(ComponentShape shape) : shape_(shape) {
  observation_.ints.resize(static_cast<std::size_t>(shape.observation_ints));
  observation_.doubles.resize(static_cast<std::size_t>(shape.observation_doubles));
}

std::string CountingEnvironment::EnvInit() {
  return "VERSION RL-Glue-3.0 PROBLEMTYPE episodic DISCOUNTFACTOR 1.0 OBSERVATIONS INTS (" +
         std::to_string(shape_.observation_ints) + " 0 100) ACTIONS INTS (0 3) REWARDS (0 100) EXTRA salt=" +
         std::to_string(shape_.salt);
}

void CountingEnvironment::Fill(int action_int, double action_double) {
  for (std::size_t i = 0; i < observation_.ints.size(); ++i) {
    observation_.ints[i] = shape_.salt + t_ + static_cast<int>(i) + action_int;
  }
  for (std::size_t i = 0; i < observation_.doubles.size(); ++i) {
    observation_.doubles[i] = 0.25 * (t_ + static_cast<double>(i)) + action_double;
  }
}

wire::AbstractTypeView CountingEnvironment::EnvStart() {
  t_ = 0;
  Fill(0, 0.0);
  return observation_;
}

client::EnvStepOutcome CountingEnvironment::EnvStep(const wire::AbstractType& action) {
  ++t_;
  ++steps_served_;
  const int action_int = action.ints.empty() ? 0 : action.ints[0];
  Fill(action_int, action.doubles.empty() ? 0.0 : action.doubles[0]);
  const bool terminal = shape_.episode_length > 0 && t_ >= shape_.episode_length;
  return {.terminal = terminal ? 1 : 0, .reward = t_ + 0.5 * action_int, .observation = observation_};
}

std::string CountingEnvironment::EnvMessage(std::string_view text) {
  return "env salt " + std::to_string(shape_.salt) + " heard '" + std::string(text) + "'";
}

wire::AbstractTypeView ParityAgent::Act(const wire::AbstractType& observation) {
  ++steps_served_;
  action_.ints[0] = std::accumulate(observation.ints.begin(), observation.ints.end(), 0) % 4;
  action_.doubles[0] = observation.doubles.empty() ? 0.0 : observation.doubles[0] / 2;
  return action_;
}

wire::AbstractTypeView ParityAgent::AgentStart(const wire::AbstractType& observation) { return Act(observation); }

wire::AbstractTypeView ParityAgent::AgentStep(double reward, const wire::AbstractType& observation) {
  rewards_seen_ += reward;
  return Act(observation);
}

std::string ParityAgent::AgentMessage(std::string_view text) {
  return "agent with task spec of " + std::to_string(task_spec_.size()) + " bytes heard '" + std::string(text) + "'";
}

}  // namespace rlbridge::testing
