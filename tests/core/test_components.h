// Small unregistered components for testing the loop: a corridor the agent walks to its end, and an
// agent that always steps right. Both append every call they receive to a shared log.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/component.h"

namespace rlbridge::testing {

using CallLog = std::vector<std::string>;

// States 0..length; action 1 moves right, 0 stays; reaching `length` is terminal; reward -1 a step.
class Corridor final : public Environment<int, int> {
 public:
  explicit Corridor(CallLog* log = nullptr) : log_(log) { current_state_.SetSingleValue(0); }
  EnvironmentDescription<int, int> Description() const override {
    EnvironmentDescription<int, int> description;
    description.state.dimensions = {{.min = 0, .max = length_.Get()}};
    description.action.dimensions = {{.min = 0, .max = 1}};
    description.discount = 0.9;
    return description;
  }
  void StartEpisode() override {
    Log("env.StartEpisode");
    current_state_.SetSingleValue(0);
    current_state_.SetTerminal(false);
  }
  double PerformAction(const Action<int>& action) override {
    Log("env.PerformAction");
    if (fail_at_step_ > 0 && ++steps_ == fail_at_step_) throw std::runtime_error("link to the robot lost");
    int position = current_state_.SingleValue() + action.SingleValue();
    current_state_.SetSingleValue(position);
    current_state_.SetTerminal(position >= length_);
    return -1;
  }
  void ExperimentEnded() override { Log("env.ExperimentEnded"); }
  void ParametersChanged() override { Log("env.ParametersChanged"); }
  std::unique_ptr<Environment> Clone() const override {
    auto copy = std::make_unique<Corridor>();
    copy->Parameters().CopyValuesFrom(Parameters());
    return copy;
  }
  void FailAtStep(int step) { fail_at_step_ = step; }

 private:
  void Log(const char* call) {
    if (log_) log_->push_back(call);
  }
  Parameter<int> length_{this, "length", 3, {1, 100}, "cells to walk", Changeable::kBeforeStart};
  CallLog* log_;
  int fail_at_step_ = 0, steps_ = 0;
};

class RightWalker final : public Agent<int, int> {
 public:
  explicit RightWalker(CallLog* log = nullptr) : log_(log) { action_.SetSingleValue(1); }
  void ExperimentStarted(const EnvironmentDescription<int, int>&) override { Log("agent.ExperimentStarted"); }
  void EpisodeStarted(const State<int>&) override { Log("agent.EpisodeStarted"); }
  const Action<int>& GetActionWhenLearning(const State<int>&) override {
    Log("agent.GetActionWhenLearning");
    action_.SetSingleValue(stride_);
    return action_;
  }
  void Learn(const Sample<int, int>& sample) override {
    Log(sample.IsTerminal() ? "agent.Learn(terminal)" : "agent.Learn");
  }
  void EpisodeEnded() override { Log("agent.EpisodeEnded"); }
  void ExperimentEnded() override { Log("agent.ExperimentEnded"); }
  const Action<int>& GetActionWhenNotLearning(const State<int>&) override { return action_; }
  void ParametersChanged() override { Log("agent.ParametersChanged"); }
  int Stride() const { return stride_; }

 private:
  void Log(const char* call) {
    if (log_) log_->push_back(call);
  }
  Parameter<int> stride_{this, "stride", 1, {0, 1}, "cells per step"};
  CallLog* log_;
  Action<int> action_{0};
};

}  // namespace rlbridge::testing
