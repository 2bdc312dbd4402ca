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

WeakTranslation findWeakTranslation(const Matrix6d& unweighted_normal_matrix, int correspondences,
                                    double per_correspondence) {
  WeakTranslation weak;
  if (correspondences <= 0 || !(per_correspondence > 0.0)) return weak;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(
      unweighted_normal_matrix.topLeftCorner<3, 3>() / correspondences);
  for (int i = 0; i < 3 && solver.eigenvalues()(i) < per_correspondence; ++i) {
    Vector6d u = Vector6d::Zero();
    u.head<3>() = solver.eigenvectors().col(i);
    weak.projector.noalias() += u * u.transpose();
    ++weak.count;
  }
  return weak;
}

Matrix6d marginalizeWeakTranslation(const Matrix6d& information, const WeakTranslation& weak) {
  if (!weak.any()) return information;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(weak.projector.topLeftCorner<3, 3>());
  Matrix6d result = information;
  for (int i = 3 - weak.count; i < 3; ++i) {  // eigenvalue 1: the weak directions
    Vector6d u = Vector6d::Zero();
    u.head<3>() = solver.eigenvectors().col(i);
    const Vector6d Iu = result * u;
    const double uIu = u.dot(Iu);
    if (uIu > 0.0) result -= Iu * Iu.transpose() / uIu;
  }
  return 0.5 * (result + result.transpose());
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
