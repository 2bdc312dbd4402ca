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

/// Translations a scan does not really measure. The unweighted normal matrix's translation
/// block, per correspondence (H_tt / correspondences), holds along a unit direction v the
/// mean squared component of the matched normals (or line normals) along v. Where the
/// geometry has nothing along v (a corridor's axis, open ground) it is not zero but the tilt
/// of normals fitted to noisy neighbours: 5 points a few decimetres apart with centimetre
/// noise tilt by 0.05-0.1 rad, i.e. 0.002-0.01 (measured 0.002-0.005 along the simulator's
/// corridor, against 0.05-0.08 along its park trail, which is real). Such information pulls
/// the scan onto the pose of the map's last keyframe, where its sampling pattern meets the
/// keyframe's own (measured on a ground-truth map: the registration returns to the last
/// keyframe from up to 1 m away). The directions v of H_tt below `per_correspondence`, as
/// 6-vectors u = [v; 0], with their projector sum u u^T.
struct WeakTranslation {
  Matrix6d projector = Matrix6d::Zero();
  int count = 0;  // 0-3
  bool any() const { return count > 0; }
};
WeakTranslation findWeakTranslation(const Matrix6d& unweighted_normal_matrix, int correspondences,
                                    double per_correspondence);

/// `information` with each direction of `weak` marginalized out by the Schur complement
/// I - I u (u^T I u)^-1 u^T I: the rotations and the other translations keep what they know
/// with the translation along u left free.
Matrix6d marginalizeWeakTranslation(const Matrix6d& information, const WeakTranslation& weak);

/// Gauss-Newton step solving H dx = -g, restricted to the directions where H is not
/// numerically singular (pseudo-inverse, relative eigenvalue cut 1e-12).
Vector6d solveNormalEquations(const Matrix6d& H, const Vector6d& g);

}  // namespace liosam::registration
