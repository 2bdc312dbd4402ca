#pragma once
// GPS position factor with the GPS-to-map alignment estimated in the graph.
//
// The map's world frame is gravity aligned but its yaw is whatever the odometry started
// with (no magnetometer needed), so the local ENU frame of the GPS (gps_converter.hpp) is
// related to it by a yaw and a translation:
//   p_map = Rz(yaw) p_enu + t,   alignment block a[4] = {yaw, tx, ty, tz}.
// Parameter blocks: pose[7] (T_world_imu; the antenna is taken to be at the IMU origin) and
// alignment[4]. Residual, in the ENU frame where the fix covariance is given:
//   e = Rz(yaw)^T (p - t) - z_enu,   r = S e
// with 3 rows when the elevation is used, else the 2 horizontal rows and tz held constant.
// Without elevation this is NOT LIO-SAM's factor: LIO-SAM keeps a z row, with the fix's z
// replaced by the newest keyframe's current z estimate and variance max(0.01, 1) = 1 m^2
// (its noise floor), a soft prior that holds z where the odometry had it at each GPS
// keyframe. Here z has no GPS row at all; it follows the odometry factors, and the tilt
// factors (tilt_factor.hpp) keep the solve from tilting keyframes (and so moving z) to fit
// the horizontal rows, which without them diverged the simulated park (see there).
#include <vector>

#include <ceres/cost_function.h>

#include "liosam/core/types.hpp"

namespace liosam::graph {

/// The alignment of the ENU frame in the map's world frame.
struct GpsAlignment {
  double yaw = 0.0;                // rad
  Vec3 translation = Vec3::Zero();  // m
  Pose T_map_enu() const;
};

/// Least-squares alignment (closed form, Umeyama without scale, rotation about z only) of
/// ENU positions to map positions: p_map ~ Rz(yaw) p_enu + t. tz is the mean height offset
/// when `use_elevation`, else 0. Needs at least 2 horizontally distinct pairs (else yaw 0).
GpsAlignment alignGps(const std::vector<Vec3>& p_enu, const std::vector<Vec3>& p_map,
                      bool use_elevation);

class GpsFactor final : public ceres::CostFunction {
 public:
  /// `covariance` (m^2, ENU) must be positive definite in the used rows.
  GpsFactor(const Vec3& p_enu, const Mat3& covariance, bool use_elevation);
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

 private:
  Vec3 p_enu_;
  Mat3 sqrt_info_;  // upper-left `rows_` x `rows_` used
  int rows_;
};

}  // namespace liosam::graph
