#pragma once
// Degeneracy detection of Zhang, Kaess and Singh (ICRA 2016), as LIO-SAM applies it: the
// eigenvectors of the 6x6 normal matrix H = sum_i w_i J_i^T J_i (tangent [dp, dtheta]) whose
// eigenvalues are below a threshold (LIO-SAM: 100, at the first iteration) span the directions
// the scan does not constrain. The solver removes its update along them, so an estimator
// keeps its (IMU) prediction there.
#include <Eigen/Core>

namespace liosam::registration {

using Matrix6d = Eigen::Matrix<double, 6, 6>;
using Vector6d = Eigen::Matrix<double, 6, 1>;

struct Degeneracy {
  Vector6d eigenvalues = Vector6d::Zero();       // of H, ascending
  Matrix6d eigenvectors = Matrix6d::Identity();  // columns, unit, matching eigenvalues
  /// Orthogonal projector onto the degenerate subspace: sum of v v^T over the eigenvectors
  /// with eigenvalue < threshold (zero when the problem is well constrained). An update is
  /// made safe by (I - projector) * update.
  Matrix6d projector = Matrix6d::Zero();
  int count = 0;  // number of degenerate directions (the first `count` eigenvectors)
  bool degenerate() const { return count > 0; }
};

Degeneracy analyzeDegeneracy(const Matrix6d& normal_matrix, double threshold);

/// Gauss-Newton step solving H dx = -g, restricted to the directions where H is not
/// numerically singular (pseudo-inverse, relative eigenvalue cut 1e-12).
Vector6d solveNormalEquations(const Matrix6d& H, const Vector6d& g);

}  // namespace liosam::registration
