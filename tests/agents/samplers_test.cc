// The samplers' draw order and formulas (COMPONENTS.md §3.3), and the Gaussian policy (§3.2).
#include "agents/tools/samplers.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "agents/tools/gaussian_policy.h"
#include "tests/core/scripted_rng.h"

namespace rlbridge {
namespace {

// Returns the given values in order.
class ListRng final : public Rng {
 public:
  explicit ListRng(std::vector<double> values) : values_(std::move(values)) {}
  double NextDouble() override { return values_.at(next_++); }
  std::size_t used() const { return next_; }

 private:
  std::vector<double> values_;
  std::size_t next_ = 0;
};

TEST(SampleFromNormalTest, TakesU1ForTheRadiusThenU2ForTheAngle) {
  ListRng rng({0.25, 0.125});
  const double z = -std::log(1.0 - 0.25), alpha = 0.125 * std::numbers::pi * 2;
  EXPECT_EQ(SampleFromNormal(rng, 1.5, 2), 1.5 + std::sqrt(z * 2) * std::cos(alpha) * 2);
  EXPECT_EQ(rng.used(), 2u);
}

TEST(SampleFromNormalTest, HasTheRequestedMeanAndStandardDeviation) {
  SeededRng rng(5, "agent");
  double sum = 0, sum_sq = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double x = SampleFromNormal(rng, 3, 0.5);
    sum += x;
    sum_sq += x * x;
  }
  const double mean = sum / n, variance = sum_sq / n - mean * mean;
  EXPECT_NEAR(mean, 3, 0.01);                   // 0.5 / √n ≈ 0.0011: 9 standard errors
  EXPECT_NEAR(std::sqrt(variance), 0.5, 0.01);  // sd of the estimate ≈ 0.0008
}

TEST(SampleIndexByWeightsTest, PicksTheFirstIndexWhoseCumulativeSumReachesTheDraw) {
  const double weights[] = {1, 2, 1};  // total 4: draws in [0,1] -> 0, (1,3] -> 1, (3,4) -> 2
  ListRng rng({0.25, 0.2500001, 0.75, 0.76, 0.0});
  EXPECT_EQ(SampleIndexByWeights(weights, 4, rng), 0);  // 1 ≤ 1: ties go to the earlier index
  EXPECT_EQ(SampleIndexByWeights(weights, 4, rng), 1);
  EXPECT_EQ(SampleIndexByWeights(weights, 4, rng), 1);
  EXPECT_EQ(SampleIndexByWeights(weights, 4, rng), 2);
  EXPECT_EQ(SampleIndexByWeights(weights, 4, rng), 0);
}

TEST(SampleIndexByWeightsTest, FallsBackToTheLastIndexWhenTheSumComesUpShort) {
  const double weights[] = {1, 1};
  ListRng rng({0.999});
  EXPECT_EQ(SampleIndexByWeights(weights, 3, rng), 1);  // draw 2.997 beyond Σ = 2
}

TEST(GaussianPolicyTest, DrawsTheNoiseDimensionByDimensionBeforeTheForwardPass) {
  GaussianPolicy policy(2, 3, 2);
  policy.SetStandardDeviation(0.5);
  testing::GoldenRatioRng rng, reference;
  const double s[] = {0.1, 0.2};
  const Eigen::VectorXd& a = policy.ActionWithNoise(s, rng);
  const double xi0 = SampleFromNormal(reference, 0, 0.5), xi1 = SampleFromNormal(reference, 0, 0.5);
  EXPECT_EQ(a[0], xi0);  // a fresh network's μ is 0
  EXPECT_EQ(a[1], xi1);
  EXPECT_EQ(policy.Noise()[1], xi1);
}

// ∇_θ ln π(a|s) with a held fixed: ln π = −|a − μ_θ(s)|²/(2σ²) + const.
TEST(GaussianPolicyTest, LnDensityGradientMatchesFiniteDifferences) {
  GaussianPolicy policy(2, 4, 2);
  policy.SetStandardDeviation(0.7);
  Eigen::VectorXd w(policy.Network().WeightCount());
  for (Eigen::Index k = 0; k < w.size(); ++k) w[k] = 0.3 * std::sin(static_cast<double>(k + 1));
  policy.Network().SetWeights(w);
  testing::GoldenRatioRng rng;
  const double s[] = {0.4, -1.1};
  const Eigen::VectorXd a = policy.ActionWithNoise(s, rng);
  Eigen::VectorXd gradient(w.size());
  policy.LnDensityGradient(gradient);
  auto ln_density = [&](const Eigen::VectorXd& weights) {
    policy.Network().SetWeights(weights);
    return -(a - policy.ActionWithoutNoise(s)).squaredNorm() / (2 * 0.7 * 0.7);
  };
  const double h = 1e-6;
  for (Eigen::Index k = 0; k < w.size(); ++k) {
    Eigen::VectorXd plus = w, minus = w;
    plus[k] += h;
    minus[k] -= h;
    EXPECT_NEAR(gradient[k], (ln_density(plus) - ln_density(minus)) / (2 * h), 1e-7) << "weight " << k;
  }
}

TEST(GaussianPolicyTest, DensityIsTheNormalDensityOfTheNoise) {
  GaussianPolicy policy(1, 2, 1);
  policy.SetStandardDeviation(2);
  ListRng rng({0.5, 0.0});  // ξ = √(2 ln 2)·2
  const double s[] = {0};
  policy.ActionWithNoise(s, rng);
  const double xi = std::sqrt(2 * std::log(2.0)) * 2;
  EXPECT_NEAR(policy.Density(), std::exp(-xi * xi / 8) / (std::sqrt(2 * std::numbers::pi) * 2), 1e-15);
}

}  // namespace
}  // namespace rlbridge
