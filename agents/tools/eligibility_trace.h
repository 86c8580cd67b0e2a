// An eligibility trace over a network's flattened weights (COMPONENTS.md §5.4 steps 2 and 4):
// z ← decay · z + ∇, with decay = γλ, then the caller adds step · δ · z to the weights. Sized once;
// no allocation per step.
#pragma once

#include <Eigen/Core>

namespace rlbridge {

class EligibilityTrace {
 public:
  EligibilityTrace() = default;
  explicit EligibilityTrace(Eigen::Index size) : z_(Eigen::VectorXd::Zero(size)) {}

  // dotRL zeroes both traces at every episode start.
  void Clear() { z_.setZero(); }
  // z_i ← z_i · decay + gradient_i, the rounding of dotRL's `dSum * (γλ) + gradient`.
  void DecayAndAdd(double decay, const Eigen::Ref<const Eigen::VectorXd>& gradient) { z_ = z_ * decay + gradient; }
  const Eigen::VectorXd& Values() const { return z_; }

 private:
  Eigen::VectorXd z_;
};

}  // namespace rlbridge
