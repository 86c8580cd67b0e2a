#include "agents/tabular_actor_critic.h"

#include <cmath>

#include "agents/tools/samplers.h"
#include "core/registry.h"

namespace rlbridge {

TabularActorCritic::TabularActorCritic() { MutableReported().Publish("td", "TD error of the last update", &td_); }

void TabularActorCritic::ExperimentStarted(const EnvironmentDescription<int, int>& description) {
  RequireTabularDimensions(description.state, description.action, "actor-critic");
  actions_ = DiscreteActions::Describe(description.action, "actor-critic");
  // V and μ: 1 + action-count cells per state.
  states_.Describe(description.state, actions_.count + 1, "actor-critic");
  v_.assign(static_cast<std::size_t>(states_.StateCount()), 0.0);
  mu_.assign(static_cast<std::size_t>(states_.StateCount() * actions_.count), 0.0);
  exp_mu_.assign(static_cast<std::size_t>(actions_.count), 0.0);
  td_ = 0;
}

double TabularActorCritic::ExpPreferences(std::int64_t s) {
  const std::span<const double> mu = MuRow(s);
  double sum = 0;
  for (std::size_t i = 0; i < mu.size(); ++i) sum += exp_mu_[i] = std::exp(mu[i]);
  return sum;
}

const Action<int>& TabularActorCritic::GetActionWhenLearning(const State<int>& state) {
  const double sum = ExpPreferences(states_.Index(state));
  action_.SetSingleValue(actions_.Value(SampleIndexByWeights(exp_mu_, sum, rng())));
  return action_;
}

// The probabilities are recomputed for the sample's state rather than cached from the action's
// draw, so a presentation step in between cannot change them; the numbers are the same.
void TabularActorCritic::Learn(const Sample<int, int>& sample) {
  const std::int64_t s = states_.Index(sample.previous_state);
  const int a = actions_.Index(sample.action, "actor-critic");
  const double next_v = sample.IsTerminal() ? 0.0 : v_[static_cast<std::size_t>(states_.Index(sample.current_state))];
  double& v = v_[static_cast<std::size_t>(s)];
  td_ = sample.reward + discount_ * next_v - v;

  const double sum_exp = ExpPreferences(s);
  const std::span<double> mu = MuRow(s);
  const double beta_mu = beta_mu_, max_mu = max_mu_;
  const bool dotrl_loop = dotrl_actor_loop_;
  for (int i = 0; i < actions_.count && (!dotrl_loop || i < exp_mu_[i]); ++i) {
    // dotRL's two expressions, for its rounding: (Σ − e_i)/Σ for the action taken, −e_i/Σ otherwise.
    if (i == a)
      mu[i] += beta_mu * td_ * (sum_exp - exp_mu_[i]) / sum_exp;
    else
      mu[i] += beta_mu * td_ * (-exp_mu_[i]) / sum_exp;
    if (mu[i] < -max_mu) mu[i] = -max_mu;
    if (mu[i] > max_mu) mu[i] = max_mu;
  }
  v += beta_v_ * td_;
}

}  // namespace rlbridge

RLBRIDGE_REGISTER_AGENT(rlbridge::TabularActorCritic, "actor-critic",
                        "tabular actor-critic with softmax preferences (dotRL, Kimura & Kobayashi)");
