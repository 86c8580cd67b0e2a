#include "core/runs/student_t.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace rlbridge {
namespace {

// With t = sqrt(nu) tan(theta) the t density becomes c cos^(nu-1)(theta) on [0, pi/2), with
// c = Gamma((nu+1)/2) / (sqrt(pi) Gamma(nu/2)): bounded and smooth for nu >= 1, so Simpson's rule
// is accurate over the whole tail, where integrating in t itself would need ever wider steps.
struct AngleDensity {
  double nu;
  double c = std::exp(std::lgamma((nu + 1) / 2) - std::lgamma(nu / 2)) / std::sqrt(std::numbers::pi);
  double operator()(double theta) const { return c * std::pow(std::cos(theta), nu - 1); }
};

// P(0 <= T <= sqrt(nu) tan(theta)).
double MassUpToAngle(const AngleDensity& density, double theta) {
  constexpr int kPanels = 2048;  // even; the error is far below 1e-10 for a smooth integrand
  const double h = theta / kPanels;
  double sum = density(0) + density(theta);
  for (int i = 1; i < kPanels; ++i) sum += (i % 2 ? 4 : 2) * density(i * h);
  return sum * h / 3;
}

}  // namespace

double StudentTQuantile(double p, double degrees_of_freedom) {
  if (!(p > 0 && p < 1) || !(degrees_of_freedom >= 1))
    throw std::invalid_argument("StudentTQuantile needs 0 < p < 1 and at least 1 degree of freedom");
  if (p < 0.5) return -StudentTQuantile(1 - p, degrees_of_freedom);
  const AngleDensity density{degrees_of_freedom};
  const double target = p - 0.5;
  // Newton's method on the mass, whose derivative is the density, kept inside a bisection bracket.
  double low = 0, high = std::numbers::pi / 2;
  double theta = std::numbers::pi / 4;
  for (int iteration = 0; iteration < 200; ++iteration) {
    const double error = MassUpToAngle(density, theta) - target;
    if (std::abs(error) < 1e-14) break;
    (error > 0 ? high : low) = theta;
    double next = theta - error / density(theta);
    if (!(next > low && next < high)) next = (low + high) / 2;
    theta = next;
  }
  return std::sqrt(degrees_of_freedom) * std::tan(theta);
}

}  // namespace rlbridge
