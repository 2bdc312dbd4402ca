#pragma once
// Support of registration_bias_benchmark: simulated scans de-skewed from the truth or from
// an IMU, features removed by the surface they lie on, the frame of the travel, and where
// edge matches on trunks and poles lie.
#include <optional>
#include <string>

#include "liosam/frontend/point_cloud.hpp"
#include "liosam/frontend/sim_feature_truth.hpp"
#include "liosam/imu/imu_buffer.hpp"
#include "liosam/sim/imu_simulator.hpp"
#include "liosam/sim/scenario.hpp"

namespace liosam::registration::bench {

/// Axes along the travel, across it (to the left) and up.
struct TravelFrame {
  Vec3 along, across, up;
  explicit TravelFrame(const Vec3& velocity);
};

/// The IMU poses the front end de-skews with over [t0, t1]: the truth every 5 ms, or IMU
/// samples (exact, or with the IMU's white noise) integrated from the true state at t0.
/// Calls must move forward in time.
class DeskewSource {
 public:
  DeskewSource(const sim::Scenario& sc, bool imu, bool noisy, double from, std::uint64_t seed);
  Trajectory poses(double t0, double t1);

 private:
  const sim::Scenario& sc_;
  bool imu_;
  sim::ImuSimulator simulator_;
  imu::ImuBuffer buffer_;
};

/// The site called `name` (frontend::test::toString), if any.
std::optional<frontend::test::Site> siteNamed(const std::string& name);

/// Removes the cloud's points (lidar frame) that lie on `site` at the pose T_world_lidar.
void dropSite(frontend::PointCloud& cloud, frontend::test::Site site, const Pose& T_world_lidar,
              const frontend::test::WorldTruth& truth);

/// Where an edge match on a vertical cylinder (tree trunk, pole) lies, for the matched point
/// p_world and `from_line`, the part of p_world - (a point of the map line) across the line:
/// the point's offset from the map line across the line of sight, positive away from the
/// cylinder's axis, and the map line's distance from the cylinder's surface, negative inside.
/// nullopt unless the point is within 0.1 m of a cylinder's surface.
struct CylinderEdgeOffset {
  double outward = 0.0;          // m
  double line_to_surface = 0.0;  // m
  bool left_silhouette = false;  // the cylinder's left edge as the sensor sees it
};
std::optional<CylinderEdgeOffset> cylinderEdgeOffset(const sim::World& world, const Vec3& sensor,
                                                     const Vec3& p_world, const Vec3& from_line);

/// Rotation about the world's up from R_from to R_to, rad.
double headingChange(const Mat3& R_to, const Mat3& R_from);

}  // namespace liosam::registration::bench
