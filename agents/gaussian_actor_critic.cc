#include "agents/gaussian_actor_critic.h"

#include <cmath>

#include "agents/tools/input_normalisation.h"
#include "core/registry.h"

namespace rlbridge {

void GaussianActorCritic::ExperimentStarted(const EnvironmentDescription<double, double>& description) {
  const char* who = "actor-critic";
  const int inputs = static_cast<int>(description.state.Dimensionality());
  const int outputs = static_cast<int>(description.action.Dimensionality());
  if (inputs < 1 || outputs < 1)
    throw std::runtime_error(std::string(who) + " needs at least one state and one action dimension; the environment has " +
                             std::to_string(inputs) + " and " + std::to_string(outputs));
  action_middle_ = Eigen::VectorXd::Zero(outputs);
  action_scale_ = Eigen::VectorXd::Zero(outputs);
  for (int i = 0; i < outputs; ++i) {
    const double min = description.action.Min(i, who), max = description.action.Max(i, who);
    if (!std::isfinite(min) || !std::isfinite(max) || !(max >= min))
      throw std::runtime_error(std::string(who) + " scales its actions into the described bounds; action dimension " +
                               std::to_string(i) + " is [" + std::to_string(min) + ", " + std::to_string(max) +
                               "], describe finite bounds with min <= max");
    action_middle_[i] = 0.5 * (max + min);
    action_scale_[i] = 0.5 * (max - min) / action_radius_;
  }
  const InputNormalisation normalisation = NormalisationFor(description.state, who);

  policy_ = GaussianPolicy(inputs, asize_, outputs);
  policy_.SetStandardDeviation(action_diffusion_);
  critic_ = MultilayerPerceptron::OneHiddenLayer(inputs, vsize_, 1);
  for (MultilayerPerceptron* network : {&policy_.Network(), &critic_}) {
    network->SetInputNormalisation(normalisation.average, normalisation.standard_deviation);
    network->InitWeights(rng());
  }
  presentation_actor_ = policy_.Network();
  actor_trace_ = EligibilityTrace(policy_.Network().WeightCount());
  critic_trace_ = EligibilityTrace(critic_.WeightCount());
  critic_output_gradient_ = Eigen::VectorXd::Ones(1);
  actor_gradient_ = Eigen::VectorXd::Zero(policy_.Network().WeightCount());
  critic_gradient_ = Eigen::VectorXd::Zero(critic_.WeightCount());
  action_.Resize(outputs);
  presentation_action_.Resize(outputs);
}

void GaussianActorCritic::EpisodeStarted(const State<double>& /*state*/) {
  actor_trace_.Clear();
  critic_trace_.Clear();
}

const Action<double>& GaussianActorCritic::GetActionWhenLearning(const State<double>& state) {
  policy_.SetStandardDeviation(action_diffusion_);
  const Eigen::VectorXd& a = policy_.ActionWithNoise(state.Values(), rng());
  for (Eigen::Index i = 0; i < a.size(); ++i) action_[i] = a[i] * action_scale_[i] + action_middle_[i];
  return action_;
}

const Action<double>& GaussianActorCritic::GetActionWhenNotLearning(const State<double>& state) {
  presentation_actor_.SetWeights(policy_.Network().Weights());
  const Eigen::VectorXd& mu = presentation_actor_.Forward(state.Values());
  for (Eigen::Index i = 0; i < mu.size(); ++i) presentation_action_[i] = mu[i] * action_scale_[i] + action_middle_[i];
  return presentation_action_;
}

void GaussianActorCritic::Learn(const Sample<double, double>& sample) {
  const double discount = discount_, decay = discount_ * lambda_;
  const double next_v = sample.IsTerminal() ? 0.0 : critic_.Forward(sample.current_state.Values())[0];
  const double v = critic_.Forward(sample.previous_state.Values())[0];
  const double td = sample.IsTerminal() ? sample.reward * reward_scalator_ - v
                                        : sample.reward * reward_scalator_ + discount * next_v - v;

  critic_.Backpropagate(critic_output_gradient_, critic_gradient_);
  critic_trace_.DecayAndAdd(decay, critic_gradient_);
  critic_.AddToWeights(critic_trace_.Values(), critic_step_size_ * td);

  policy_.LnDensityGradient(actor_gradient_);
  actor_trace_.DecayAndAdd(decay, actor_gradient_);
  policy_.Network().AddToWeights(actor_trace_.Values(), actor_step_size_ * td);
}

}  // namespace rlbridge

RLBRIDGE_REGISTER_AGENT(rlbridge::GaussianActorCritic, "actor-critic",
                        "neural actor-critic with a Gaussian policy, eligibility traces (dotRL)");
