#pragma once
// Motion compensation ("de-skew") of a sweep, full SE(3): every point is moved into the
// lidar frame at the END of the scan (the time of its latest point), using the pose at the
// point's own time:
//   T_world_lidar(t) = T_world_imu(t) * T_imu_lidar
//   p_end = T_world_lidar(t_end)^-1 * T_world_lidar(t_i) * p_i
// The motion comes from the IMU-propagated trajectory (T_world_imu samples, interpolated
// with slerp, normalized lerp below 0.01 rad, + linear translation) or, when the IMU does
// not cover the scan, from a constant body twist estimated from the previous two scan poses.
// Times here are seconds relative to the scan stamp (double).
#include <optional>
#include <vector>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "liosam/core/types.hpp"

namespace liosam::frontend {

/// A constant twist of the IMU (body) frame, both vectors in the body frame at the scan
/// end t_e: T_imu(t_e)_imu(t_e + dt) = ( Exp(angular_velocity * dt), linear_velocity * dt ),
/// used for dt <= 0 (back over the scan).
struct ConstantVelocity {
  Vec3 angular_velocity = Vec3::Zero();  // rad/s
  Vec3 linear_velocity = Vec3::Zero();   // m/s
};

/// The twist of `newer` (T_world_imu) that, applied back over dt = older.t - newer.t,
/// reproduces `older` exactly: angular velocity Log(R_older^T R_newer) / dt, linear velocity
/// R_newer^T (p_newer - p_older) / dt. Zero twist when the stamps are not increasing.
ConstantVelocity constantVelocityFromPoses(const StampedPose& older, const StampedPose& newer);

/// Poses T_lidarEnd_imu(t) at sample times, ready for per-point interpolation.
struct ScanMotion {
  std::vector<double> t;   // s after the scan stamp, strictly increasing, >= 2 samples
  std::vector<Quat> q;     // rotation of T_lidarEnd_imu(t_k), same hemisphere as q[k-1]
  std::vector<Vec3> p;     // translation of T_lidarEnd_imu(t_k)
  std::vector<double> angle;    // slerp angle of segment k (q[k] -> q[k+1]), radians
  std::vector<double> inv_sin;  // 1 / sin(angle[k]), 0 where a normalized lerp is used
  std::vector<double> cot;      // cos(angle[k]) / sin(angle[k]), 0 where a normalized lerp is used
  Pose T_imu_lidar = Pose::Identity();
};

/// Motion from an IMU-propagated trajectory of T_world_imu (absolute times). nullopt when
/// the trajectory is unusable (fewer than 2 samples, times not increasing, non-finite) or
/// does not cover [scan_first, scan_last] (relative to `stamp`) to within
/// `max_extrapolation` seconds at either end (the end segments are then extended at their
/// own rate). Times outside the samples are always extrapolated from the end segments.
std::optional<ScanMotion> motionFromTrajectory(const Trajectory& T_world_imu,
                                               const Pose& T_imu_lidar, double stamp,
                                               double scan_first, double scan_last,
                                               double max_extrapolation);

/// Motion from a constant twist over [scan_first, scan_last] (exact for a constant twist).
ScanMotion motionFromConstantVelocity(const ConstantVelocity& twist, const Pose& T_imu_lidar,
                                      double scan_first, double scan_last);

/// T_lidarEnd_lidar(t): maps a point measured at time t into the scan-end lidar frame.
Pose lidarEndFromLidarAt(const ScanMotion& motion, double t);

/// The same applied to one point (the hot path: no matrix built).
Eigen::Vector3d toScanEnd(const ScanMotion& motion, double t, const Eigen::Vector3d& p_lidar);

/// Every point (measured at its own `time`) moved into the scan-end lidar frame.
template <typename PointT>
std::vector<Eigen::Vector3f> deskewToScanEnd(const ScanMotion& motion,
                                             const std::vector<PointT>& points) {
  std::vector<Eigen::Vector3f> out(points.size());
  // Points in parallel (each writes its own slot: the same result as in sequence).
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, points.size(), 1024),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      for (std::size_t i = r.begin(); i < r.end(); ++i) {
                        const auto& p = points[i];
                        out[i] = toScanEnd(motion, p.time, p.xyz.template cast<double>())
                                     .template cast<float>();
                      }
                    });
  return out;
}

}  // namespace liosam::frontend
