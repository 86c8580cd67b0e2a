// A multilayer perceptron (dotRL's MLPerceptron / ANeuralAprx, COMPONENTS.md §3.1) on Eigen.
//
//   MultilayerPerceptron actor = MultilayerPerceptron::OneHiddenLayer(5, 20, 4);  // 5 -> 20 atan -> 4 linear
//   actor.SetInputNormalisation(average, standard_deviation);
//   actor.InitWeights(rng);
//   const Eigen::VectorXd& theta = actor.Forward(state.Values());
//   actor.Backpropagate(output_gradient, weight_gradient);   // ∂(Σ_j g_j out_j)/∂w
//   actor.AddToWeights(weight_gradient, step);               // w += step · v: gradient ascent
//
// A neuron computes f(X) with X = Σ_k w_k in_k + bias. Input i enters as (x_i − avg_i)/std_i.
// Weights live in one vector in dotRL's flattened order: layer by layer, neuron by neuron, the
// neuron's input weights then its bias. Each layer is a row-major (neurons × (inputs + 1)) matrix
// mapped over its segment of that vector, so Get/SetWeights, AddToWeights, gradients and
// eligibility traces are all plain vectors of WeightCount() elements.
//
// Every buffer is sized by the constructor; Forward, Backpropagate and AddToWeights allocate nothing.
// Backpropagate uses the activations of the most recent Forward and the current weights (dotRL's
// contract, which its (double, int) actor-critic relies on, §8 #28).
#pragma once

#include <Eigen/Core>
#include <span>
#include <vector>

#include "core/rng.h"

namespace rlbridge {

enum class Activation {
  kLinear,    // f(X) = X
  kLogistic,  // f(X) = 1 / (1 + e^−X); dotRL's "Expotential"
  kAtan,      // f(X) = atan X; dotRL's "Arcustangent", the only hidden unit its agents use
};

struct LayerShape {
  int width;
  Activation activation;
};

class MultilayerPerceptron {
 public:
  // Empty (no inputs, no layers); assign a built one before use.
  MultilayerPerceptron() = default;
  // Layers from the first hidden one to the output layer; at least one, each at least one wide.
  // Throws std::invalid_argument otherwise.
  MultilayerPerceptron(int input_dimension, std::vector<LayerShape> layers);
  // dotRL's ANeuralAprx.Init: one hidden layer and linear outputs.
  static MultilayerPerceptron OneHiddenLayer(int input_dimension, int hidden_width, int output_dimension,
                                             Activation hidden = Activation::kAtan);

  int InputDimension() const { return input_dimension_; }
  int OutputDimension() const { return static_cast<int>(output_.size()); }
  Eigen::Index WeightCount() const { return weights_.size(); }

  // Input i is fed as (x_i − average_i) / standard_deviation_i; the default is (0, 1). Throws
  // std::invalid_argument for a wrong length or a standard deviation that is not > 0 (or not finite).
  void SetInputNormalisation(std::span<const double> average, std::span<const double> standard_deviation);

  // dotRL's InitWeights(): every weight of a hidden neuron, bias included, from N(0, 1) drawn with
  // SampleFromNormal (two draws each, in the flattened order); every output weight 0, so a fresh
  // network outputs exactly 0. (dotRL drew the output weights from N(0, 0²); the result is the same
  // 0, so no draws are spent on them.)
  void InitWeights(Rng& rng);

  // The outputs for one input of InputDimension() values; valid until the next Forward.
  const Eigen::VectorXd& Forward(std::span<const double> input);
  const Eigen::VectorXd& Output() const { return output_; }

  // weight_gradient = ∂(Σ_j g_j out_j)/∂w at the last Forward's activations and the current weights,
  // in the flattened order. Sizes: OutputDimension() and WeightCount().
  void Backpropagate(const Eigen::Ref<const Eigen::VectorXd>& output_gradient,
                     Eigen::Ref<Eigen::VectorXd> weight_gradient);

  // w += scale · v (dotRL's AddToWeights; with a gradient from Backpropagate this is ascent).
  void AddToWeights(const Eigen::Ref<const Eigen::VectorXd>& v, double scale) { weights_ += v * scale; }
  const Eigen::VectorXd& Weights() const { return weights_; }
  void SetWeights(const Eigen::Ref<const Eigen::VectorXd>& weights);

 private:
  using RowMajorMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  struct Layer {
    int inputs;
    int width;
    Activation activation;
    Eigen::Index offset;  // of its first weight in the flattened vector
  };
  Eigen::Map<const RowMajorMatrix> LayerWeights(const Layer& layer) const {
    return {weights_.data() + layer.offset, layer.width, layer.inputs + 1};
  }
  // The activations a layer produced: the next layer's input without its trailing 1, or the output.
  Eigen::Ref<Eigen::VectorXd> LayerOutput(std::size_t l);

  int input_dimension_ = 0;
  std::vector<Layer> layers_;
  Eigen::VectorXd weights_;
  Eigen::VectorXd average_, standard_deviation_;
  std::vector<Eigen::VectorXd> layer_inputs_;  // per layer: its inputs followed by the constant 1
  std::vector<Eigen::VectorXd> sums_;          // per layer: X of each neuron at the last Forward
  std::vector<Eigen::VectorXd> deltas_;        // per layer: ∂L/∂X during Backpropagate
  std::vector<Eigen::VectorXd> errors_;        // per layer: ∂L/∂(layer output) during Backpropagate
  Eigen::VectorXd output_;
};

}  // namespace rlbridge
