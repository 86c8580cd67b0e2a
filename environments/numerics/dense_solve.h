// Small dense solves for the equations of motion M(q) q'' = rhs, through Eigen instead of dotRL's
// MathNet DenseLU / DenseMatrix.Inverse (COMPONENTS.md §3.4): solve, never form the inverse.
//
// With fixed-size Eigen types (Eigen::Matrix3d, Eigen::Matrix<double, 4, 4>) the factorisations live
// on the stack, so a step that calls these allocates nothing. Results agree with dotRL's LU to about
// 1e-15 relative for the well-conditioned mass matrices of the shipped models.
#pragma once

#include <Eigen/Dense>

namespace rlbridge::numerics {

// A symmetric positive (semi)definite matrix, such as a mass matrix: LDLT with pivoting.
template <class Matrix, class Rhs>
auto SolveSymmetric(const Eigen::MatrixBase<Matrix>& matrix, const Eigen::MatrixBase<Rhs>& rhs) {
  using Result = Eigen::Matrix<typename Rhs::Scalar, Rhs::RowsAtCompileTime, Rhs::ColsAtCompileTime>;
  return Result(matrix.ldlt().solve(rhs));
}

// Any square matrix that is not known to be symmetric: LU with partial pivoting (dotRL's DenseLU).
template <class Matrix, class Rhs>
auto Solve(const Eigen::MatrixBase<Matrix>& matrix, const Eigen::MatrixBase<Rhs>& rhs) {
  using Result = Eigen::Matrix<typename Rhs::Scalar, Rhs::RowsAtCompileTime, Rhs::ColsAtCompileTime>;
  return Result(matrix.partialPivLu().solve(rhs));
}

// A 2x2 system by Cramer's rule: one division, no pivoting branches. For a 2x2 matrix this is as
// accurate as LU (the same products, one rounding more at most) and several times faster, which
// matters in the acrobot's inner loop. The caller guarantees det != 0 (a mass matrix).
inline Eigen::Vector2d Solve2x2(const Eigen::Matrix2d& m, const Eigen::Vector2d& rhs) {
  const double inverse_det = 1.0 / (m(0, 0) * m(1, 1) - m(0, 1) * m(1, 0));
  return {(m(1, 1) * rhs(0) - m(0, 1) * rhs(1)) * inverse_det, (m(0, 0) * rhs(1) - m(1, 0) * rhs(0)) * inverse_det};
}

}  // namespace rlbridge::numerics
