#pragma once
// Least-squares alignment of an estimated trajectory onto the ground truth (Umeyama 1991):
// find s, R, t minimising sum |gt_i - (s R est_i + t)|^2, with s = 1 for SE(3). Yaw: R a
// rotation about z only (4 DoF), for gravity-aligned frames, where SE(3) leaves the roll
// about a near-straight path to the noise (tens of degrees of "rotation error" on a
// straight walk).
#include <string>
#include <vector>

#include "liosam/core/types.hpp"

namespace liosam::eval {

enum class Alignment { None, SE3, Sim3, Yaw };

std::string toString(Alignment a);
/// "none", "se3", "sim3", "yaw"; throws std::invalid_argument otherwise.
Alignment parseAlignment(const std::string& text);

/// p_gt ~= scale * R * p_est + t.
struct Similarity {
  Mat3 R = Mat3::Identity();
  Vec3 t = Vec3::Zero();
  double scale = 1.0;

  Vec3 apply(const Vec3& p) const { return scale * (R * p) + t; }
  /// The pose with its position mapped and its rotation turned by R.
  Pose apply(const Pose& T) const;
};

/// Needs at least 3 non-collinear points for a unique rotation; with fewer (or a degenerate
/// set) the rotation stays as well determined as the data allow (identity for one point).
Similarity umeyama(const std::vector<Vec3>& est, const std::vector<Vec3>& gt, bool with_scale);

/// The 4-DoF alignment: rotation about z and a translation (scale 1). Closed form.
Similarity alignYaw(const std::vector<Vec3>& est, const std::vector<Vec3>& gt);

}  // namespace liosam::eval
