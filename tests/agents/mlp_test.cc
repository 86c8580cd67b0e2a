// The perceptron against hand computation and finite differences (COMPONENTS.md §3.1).
#include "agents/tools/mlp.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "agents/tools/samplers.h"
#include "tests/core/scripted_rng.h"

namespace rlbridge {
namespace {

using ::testing::HasSubstr;

Eigen::VectorXd SineWeights(Eigen::Index count) {
  Eigen::VectorXd w(count);
  for (Eigen::Index k = 0; k < count; ++k) w[k] = 0.3 * std::sin(static_cast<double>(k + 1));
  return w;
}

TEST(MultilayerPerceptronTest, WeightCountIsDotRLsFormula) {
  // size·(in + 1) + out·(size + 1): the golden traces' 204 and 351 for cart-pole's 5 inputs.
  EXPECT_EQ(MultilayerPerceptron::OneHiddenLayer(5, 20, 4).WeightCount(), 204);
  EXPECT_EQ(MultilayerPerceptron::OneHiddenLayer(5, 50, 1).WeightCount(), 351);
  EXPECT_EQ(MultilayerPerceptron::OneHiddenLayer(6, 20, 3).WeightCount(), 203);
}

// 2 inputs -> 2 atan -> 1 linear, weights in the flattened order: neuron by neuron, inputs then bias.
TEST(MultilayerPerceptronTest, ForwardUsesTheFlattenedOrderAndTheNormalisedInput) {
  MultilayerPerceptron net = MultilayerPerceptron::OneHiddenLayer(2, 2, 1);
  const double avg[] = {1, -1}, std[] = {2, 4};
  net.SetInputNormalisation(avg, std);
  const Eigen::VectorXd w = SineWeights(net.WeightCount());
  net.SetWeights(w);
  const double x[] = {3, 7};
  const double in0 = (3 - 1) / 2.0, in1 = (7 + 1) / 4.0;
  const double h0 = std::atan(w[0] * in0 + w[1] * in1 + w[2]);
  const double h1 = std::atan(w[3] * in0 + w[4] * in1 + w[5]);
  EXPECT_NEAR(net.Forward(x)[0], w[6] * h0 + w[7] * h1 + w[8], 1e-15);
}

TEST(MultilayerPerceptronTest, InitDrawsHiddenWeightsFromTheNormalSamplerAndZeroesTheOutputLayer) {
  MultilayerPerceptron net = MultilayerPerceptron::OneHiddenLayer(3, 4, 2);
  testing::GoldenRatioRng rng, reference;
  net.InitWeights(rng);
  const Eigen::Index hidden = 4 * (3 + 1);
  for (Eigen::Index k = 0; k < hidden; ++k) EXPECT_EQ(net.Weights()[k], SampleFromNormal(reference, 0, 1)) << k;
  EXPECT_TRUE(net.Weights().tail(net.WeightCount() - hidden).isZero(0));
  const double x[] = {0.3, -2, 5};
  EXPECT_TRUE(net.Forward(x).isZero(0));
  EXPECT_EQ(rng.NextDouble(), reference.NextDouble());  // no draws spent on the output layer
}

TEST(MultilayerPerceptronTest, RejectsANonPositiveStandardDeviationNamingTheInput) {
  MultilayerPerceptron net = MultilayerPerceptron::OneHiddenLayer(2, 3, 1);
  const double avg[] = {0, 0}, std[] = {1, 0};
  try {
    net.SetInputNormalisation(avg, std);
    FAIL() << "accepted a zero standard deviation";
  } catch (const std::invalid_argument& error) {
    EXPECT_THAT(error.what(), HasSubstr("input 1"));
    EXPECT_THAT(error.what(), HasSubstr("must be finite and > 0"));
  }
}

// ∂(Σ_j g_j out_j)/∂w_k against central differences, for every weight.
void ExpectGradientMatchesFiniteDifferences(MultilayerPerceptron net, std::span<const double> x,
                                            const Eigen::VectorXd& g) {
  net.Forward(x);
  Eigen::VectorXd gradient(net.WeightCount());
  net.Backpropagate(g, gradient);
  const Eigen::VectorXd w = net.Weights();
  const double h = 1e-6;
  for (Eigen::Index k = 0; k < w.size(); ++k) {
    Eigen::VectorXd plus = w, minus = w;
    plus[k] += h;
    minus[k] -= h;
    net.SetWeights(plus);
    const double up = g.dot(net.Forward(x));
    net.SetWeights(minus);
    const double down = g.dot(net.Forward(x));
    EXPECT_NEAR(gradient[k], (up - down) / (2 * h), 1e-7 * (1 + std::abs(gradient[k]))) << "weight " << k;
  }
}

TEST(MultilayerPerceptronTest, AtanNetworkGradientMatchesFiniteDifferences) {
  MultilayerPerceptron net = MultilayerPerceptron::OneHiddenLayer(3, 5, 2);
  const double avg[] = {0.5, -1, 2}, std[] = {1.5, 0.5, 3};
  net.SetInputNormalisation(avg, std);
  net.SetWeights(SineWeights(net.WeightCount()));
  const double x[] = {0.2, -0.7, 4};
  ExpectGradientMatchesFiniteDifferences(std::move(net), x, Eigen::Vector2d(0.7, -1.3));
}

TEST(MultilayerPerceptronTest, DeeperMixedNetworkGradientMatchesFiniteDifferences) {
  MultilayerPerceptron net(2, {{4, Activation::kLogistic}, {3, Activation::kAtan}, {2, Activation::kLinear}});
  net.SetWeights(SineWeights(net.WeightCount()) * 2);
  const double x[] = {0.9, -0.4};
  ExpectGradientMatchesFiniteDifferences(std::move(net), x, Eigen::Vector2d(-0.5, 2));
}

TEST(MultilayerPerceptronTest, AddingTheGradientIncreasesTheWeightedOutput) {
  MultilayerPerceptron net = MultilayerPerceptron::OneHiddenLayer(2, 6, 3);
  net.SetWeights(SineWeights(net.WeightCount()));
  const double x[] = {1, 2};
  const Eigen::Vector3d g(1, -2, 0.5);
  const double before = g.dot(net.Forward(x));
  Eigen::VectorXd gradient(net.WeightCount());
  net.Backpropagate(g, gradient);
  net.AddToWeights(gradient, 1e-3);
  EXPECT_GT(g.dot(net.Forward(x)), before);
}

// dotRL's contract: backpropagation uses the last forward pass's activations with the current
// weights, even after the weights changed (COMPONENTS.md §8 #28).
TEST(MultilayerPerceptronTest, BackpropagationUsesTheLastForwardPassWithTheCurrentWeights) {
  MultilayerPerceptron net = MultilayerPerceptron::OneHiddenLayer(1, 2, 1);
  net.SetWeights(SineWeights(net.WeightCount()));
  const double x[] = {0.8};
  net.Forward(x);
  const double in = 0.8;
  const Eigen::VectorXd w0 = net.Weights();
  const double x0 = w0[0] * in + w0[1];  // hidden neuron 0's sum before the change
  Eigen::VectorXd w1 = w0;
  w1[0] = 3;   // hidden neuron 0's input weight: its stored sum stays x0
  w1[4] = -2;  // the output's weight on hidden neuron 0: used as it is now
  net.SetWeights(w1);
  Eigen::VectorXd gradient(net.WeightCount());
  net.Backpropagate(Eigen::VectorXd::Ones(1), gradient);
  EXPECT_DOUBLE_EQ(gradient[0], -2 / (1 + x0 * x0) * in);  // new output weight, old activation
}

}  // namespace
}  // namespace rlbridge
