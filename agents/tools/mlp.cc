#include "agents/tools/mlp.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "agents/tools/samplers.h"

namespace rlbridge {

namespace {

double Apply(Activation activation, double x) {
  switch (activation) {
    case Activation::kLinear:
      return x;
    case Activation::kLogistic:
      return 1.0 / (1.0 + std::exp(-x));
    case Activation::kAtan:
      return std::atan(x);
  }
  return x;
}

// f′ as dotRL writes it, from the sum X and the output y = f(X).
double Derivative(Activation activation, double x, double y) {
  switch (activation) {
    case Activation::kLinear:
      return 1;
    case Activation::kLogistic:
      return y * (1.0 - y);
    case Activation::kAtan:
      return 1.0 / (1.0 + x * x);
  }
  return 1;
}

}  // namespace

MultilayerPerceptron::MultilayerPerceptron(int input_dimension, std::vector<LayerShape> layers)
    : input_dimension_(input_dimension) {
  if (input_dimension < 1 || layers.empty())
    throw std::invalid_argument("multilayer perceptron: needs at least one input and one layer (got " +
                                std::to_string(input_dimension) + " inputs, " + std::to_string(layers.size()) +
                                " layers)");
  Eigen::Index offset = 0;
  int inputs = input_dimension;
  for (const LayerShape& shape : layers) {
    if (shape.width < 1)
      throw std::invalid_argument("multilayer perceptron: layer " + std::to_string(layers_.size()) + " has width " +
                                  std::to_string(shape.width) + "; every layer needs at least one neuron");
    layers_.push_back({inputs, shape.width, shape.activation, offset});
    offset += static_cast<Eigen::Index>(shape.width) * (inputs + 1);
    inputs = shape.width;
  }
  weights_ = Eigen::VectorXd::Zero(offset);
  average_ = Eigen::VectorXd::Zero(input_dimension);
  standard_deviation_ = Eigen::VectorXd::Ones(input_dimension);
  for (const Layer& layer : layers_) {
    layer_inputs_.push_back(Eigen::VectorXd::Zero(layer.inputs + 1));
    layer_inputs_.back()[layer.inputs] = 1;  // the bias input
    sums_.push_back(Eigen::VectorXd::Zero(layer.width));
    deltas_.push_back(Eigen::VectorXd::Zero(layer.width));
    errors_.push_back(Eigen::VectorXd::Zero(layer.width));
  }
  output_ = Eigen::VectorXd::Zero(layers_.back().width);
}

MultilayerPerceptron MultilayerPerceptron::OneHiddenLayer(int input_dimension, int hidden_width, int output_dimension,
                                                          Activation hidden) {
  return MultilayerPerceptron(input_dimension, {{hidden_width, hidden}, {output_dimension, Activation::kLinear}});
}

void MultilayerPerceptron::SetInputNormalisation(std::span<const double> average,
                                                 std::span<const double> standard_deviation) {
  if (average.size() != static_cast<std::size_t>(input_dimension_) ||
      standard_deviation.size() != static_cast<std::size_t>(input_dimension_))
    throw std::invalid_argument("multilayer perceptron: input normalisation needs " + std::to_string(input_dimension_) +
                                " averages and standard deviations, got " + std::to_string(average.size()) + " and " +
                                std::to_string(standard_deviation.size()));
  for (int i = 0; i < input_dimension_; ++i) {
    // Written so that NaN fails too.
    if (!(standard_deviation[i] > 0) || !std::isfinite(standard_deviation[i]) || !std::isfinite(average[i]))
      throw std::invalid_argument("multilayer perceptron: input " + std::to_string(i) + " has average " +
                                  std::to_string(average[i]) + " and standard deviation " +
                                  std::to_string(standard_deviation[i]) +
                                  "; the standard deviation must be finite and > 0 and the average finite");
  }
  for (int i = 0; i < input_dimension_; ++i) {
    average_[i] = average[i];
    standard_deviation_[i] = standard_deviation[i];
  }
}

void MultilayerPerceptron::InitWeights(Rng& rng) {
  const Eigen::Index hidden_weights = layers_.back().offset;
  for (Eigen::Index k = 0; k < hidden_weights; ++k) weights_[k] = SampleFromNormal(rng, 0, 1);
  weights_.tail(weights_.size() - hidden_weights).setZero();
}

Eigen::Ref<Eigen::VectorXd> MultilayerPerceptron::LayerOutput(std::size_t l) {
  if (l + 1 < layers_.size()) return layer_inputs_[l + 1].head(layers_[l].width);
  return output_;
}

const Eigen::VectorXd& MultilayerPerceptron::Forward(std::span<const double> input) {
  if (input.size() != static_cast<std::size_t>(input_dimension_))
    throw std::invalid_argument("multilayer perceptron: input has " + std::to_string(input.size()) +
                                " values, the network " + std::to_string(input_dimension_));
  Eigen::VectorXd& first = layer_inputs_.front();
  // Divided, not multiplied by a reciprocal: dotRL's rounding.
  for (int i = 0; i < input_dimension_; ++i) first[i] = (input[i] - average_[i]) / standard_deviation_[i];
  for (std::size_t l = 0; l < layers_.size(); ++l) {
    const Layer& layer = layers_[l];
    sums_[l].noalias() = LayerWeights(layer) * layer_inputs_[l];
    Eigen::Ref<Eigen::VectorXd> out = LayerOutput(l);
    for (int j = 0; j < layer.width; ++j) out[j] = Apply(layer.activation, sums_[l][j]);
  }
  return output_;
}

void MultilayerPerceptron::Backpropagate(const Eigen::Ref<const Eigen::VectorXd>& output_gradient,
                                         Eigen::Ref<Eigen::VectorXd> weight_gradient) {
  if (output_gradient.size() != output_.size() || weight_gradient.size() != weights_.size())
    throw std::invalid_argument("multilayer perceptron: backpropagation needs an output gradient of " +
                                std::to_string(output_.size()) + " and a weight gradient of " +
                                std::to_string(weights_.size()) + " values, got " +
                                std::to_string(output_gradient.size()) + " and " +
                                std::to_string(weight_gradient.size()));
  errors_.back() = output_gradient;
  for (std::size_t l = layers_.size(); l-- > 0;) {
    const Layer& layer = layers_[l];
    const Eigen::Ref<const Eigen::VectorXd> out = LayerOutput(l);
    // δ_j = (∂L/∂y_j) · f′(X_j, y_j), in dotRL's order of the two factors.
    for (int j = 0; j < layer.width; ++j)
      deltas_[l][j] = errors_[l][j] * Derivative(layer.activation, sums_[l][j], out[j]);
    const auto weights = LayerWeights(layer);
    if (l > 0) errors_[l - 1].noalias() = weights.leftCols(layer.inputs).transpose() * deltas_[l];
    Eigen::Map<RowMajorMatrix> gradient(weight_gradient.data() + layer.offset, layer.width, layer.inputs + 1);
    gradient.noalias() = deltas_[l] * layer_inputs_[l].transpose();
  }
}

void MultilayerPerceptron::SetWeights(const Eigen::Ref<const Eigen::VectorXd>& weights) {
  if (weights.size() != weights_.size())
    throw std::invalid_argument("multilayer perceptron: SetWeights got " + std::to_string(weights.size()) +
                                " weights, the network has " + std::to_string(weights_.size()));
  weights_ = weights;
}

}  // namespace rlbridge
