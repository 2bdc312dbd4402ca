#include "liosam/registration/degeneracy.hpp"

#include <Eigen/Eigenvalues>

namespace liosam::registration {

Degeneracy analyzeDegeneracy(const Matrix6d& normal_matrix, double threshold) {
  const Eigen::SelfAdjointEigenSolver<Matrix6d> solver(normal_matrix);
  Degeneracy result;
  result.eigenvalues = solver.eigenvalues();
  result.eigenvectors = solver.eigenvectors();
  for (int i = 0; i < 6 && result.eigenvalues(i) < threshold; ++i) {
    const Vector6d v = result.eigenvectors.col(i);
    result.projector.noalias() += v * v.transpose();
    ++result.count;
  }
  return result;
}

Vector6d solveNormalEquations(const Matrix6d& H, const Vector6d& g) {
  const Eigen::SelfAdjointEigenSolver<Matrix6d> solver(H);
  const Vector6d& lambda = solver.eigenvalues();
  const double cut = 1e-12 * lambda(5);
  Vector6d dx = Vector6d::Zero();
  for (int i = 0; i < 6; ++i) {
    if (lambda(i) <= cut) continue;
    const Vector6d v = solver.eigenvectors().col(i);
    dx -= v * (v.dot(g) / lambda(i));
  }
  return dx;
}

}  // namespace liosam::registration
