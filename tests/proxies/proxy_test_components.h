// Small unregistered native components of every problem type, for driving the rlglue proxies from
// the other side: a corridor the agent walks to its end, and an agent that always steps right and
// remembers what it saw.
#pragma once

#include <memory>
#include <vector>

#include "core/component.h"

namespace rlbridge::proxies::testing {

// Positions 0..length; an action above 0.5 moves right, otherwise stays; reaching `length` is
// terminal; -1 reward a step.
template <class S, class A>
class Corridor final : public Environment<S, A> {
 public:
  explicit Corridor(int length = 3) : length_(length) { this->current_state_.SetSingleValue(0); }
  EnvironmentDescription<S, A> Description() const override {
    EnvironmentDescription<S, A> description;
    description.state.dimensions = {{.min = S{0}, .max = static_cast<S>(length_)}};
    description.action.dimensions = {{.min = A{0}, .max = A{1}}};
    description.reward = {.min = -1.0, .max = -1.0};
    description.discount = 0.9;
    return description;
  }
  void StartEpisode() override {
    position_ = 0;
    Observe();
  }
  double PerformAction(const Action<A>& action) override {
    if (action[0] > 0.5) ++position_;
    Observe();
    return -1;
  }
  std::unique_ptr<Environment<S, A>> Clone() const override { return std::make_unique<Corridor>(length_); }

 private:
  void Observe() {
    this->current_state_.SetSingleValue(static_cast<S>(position_));
    this->current_state_.SetTerminal(position_ >= length_);
  }
  int length_;
  int position_ = 0;
};

// The corridor seen as (position, length): a state of two values against an action of one, so a
// proxy that sizes one from the other is caught.
template <class S, class A>
class MeasuredCorridor final : public Environment<S, A> {
 public:
  explicit MeasuredCorridor(int length = 3) : length_(length) { Observe(); }
  EnvironmentDescription<S, A> Description() const override {
    EnvironmentDescription<S, A> description;
    description.state.dimensions = {{.min = S{0}, .max = static_cast<S>(length_)},
                                    {.min = static_cast<S>(length_), .max = static_cast<S>(length_)}};
    description.action.dimensions = {{.min = A{0}, .max = A{1}}};
    description.reward = {.min = -1.0, .max = -1.0};
    description.discount = 0.9;
    return description;
  }
  void StartEpisode() override {
    position_ = 0;
    Observe();
  }
  double PerformAction(const Action<A>& action) override {
    if (action[0] > 0.5) ++position_;
    Observe();
    return -1;
  }
  std::unique_ptr<Environment<S, A>> Clone() const override { return std::make_unique<MeasuredCorridor>(length_); }

 private:
  void Observe() {
    this->current_state_.Resize(2);
    this->current_state_[0] = static_cast<S>(position_);
    this->current_state_[1] = static_cast<S>(length_);
    this->current_state_.SetTerminal(position_ >= length_);
  }
  int length_;
  int position_ = 0;
};

template <class S, class A>
class RightWalker final : public Agent<S, A> {
 public:
  RightWalker() { action_.SetSingleValue(A{1}); }
  void ExperimentStarted(const EnvironmentDescription<S, A>& description) override { seen_description = description; }
  const Action<A>& GetActionWhenLearning(const State<S>& state) override {
    states.push_back(state);
    return action_;
  }
  void Learn(const Sample<S, A>& sample) override {
    rewards.push_back(sample.reward);
    terminal_flags.push_back(sample.IsTerminal());
  }
  const Action<A>& GetActionWhenNotLearning(const State<S>&) override { return action_; }

  EnvironmentDescription<S, A> seen_description;
  std::vector<State<S>> states;
  std::vector<double> rewards;
  std::vector<bool> terminal_flags;

 private:
  Action<A> action_;
};

}  // namespace rlbridge::proxies::testing
