#pragma once
// Feature clouds as registration consumes them: positions only, stored as float (a world
// coordinate of 10 km still resolves 1 mm); every computation on them is done in double.
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace liosam::registration {

using PointCloud = std::vector<Eigen::Vector3f>;

/// T_a_b applied to a cloud in frame b: the same points in frame a (computed in double).
inline PointCloud transformCloud(const PointCloud& points_b, const Eigen::Isometry3d& T_a_b) {
  PointCloud points_a;
  points_a.reserve(points_b.size());
  for (const Eigen::Vector3f& p : points_b) {
    points_a.push_back((T_a_b * p.cast<double>()).cast<float>());
  }
  return points_a;
}

}  // namespace liosam::registration
