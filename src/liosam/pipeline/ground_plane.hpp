#pragma once
// The largest plane of a cloud near the sensor: in a lidar scan taken on the ground it is
// the ground itself (a VLP-16's lower beams all end on it). Used by the extrinsic check to
// tell which way is up in the lidar frame without the IMU.
#include <cstddef>
#include <optional>

#include "liosam/core/types.hpp"
#include "liosam/frontend/point_cloud.hpp"

namespace liosam::pipeline {

/// normal . p + offset = 0 with a unit normal pointing at the sensor's side (offset >= 0:
/// the cloud's origin is on the side the normal points to).
struct Plane {
  Vec3 normal = Vec3::UnitZ();
  double offset = 0.0;
  std::size_t inliers = 0;
};

struct PlaneSearch {
  double max_range = 30.0;   // m: points beyond are ignored (the ground is dense near)
  double tolerance = 0.15;   // m: inlier distance (terrain is not flat over 30 m)
  int hypotheses = 200;      // RANSAC triples, drawn deterministically
  std::size_t min_inliers = 200;
};

/// The plane with the most inliers among `search.hypotheses` triples of points within
/// max_range, refined by least squares on its inliers; none when no plane has min_inliers.
/// The same cloud always gives the same plane (the triples come from a fixed sequence).
std::optional<Plane> largestPlane(const frontend::PointCloud& cloud, const PlaneSearch& search = {});

}  // namespace liosam::pipeline
