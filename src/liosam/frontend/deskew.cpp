#include "liosam/frontend/deskew.hpp"

#include <algorithm>
#include <cmath>

#include "liosam/core/so3.hpp"

namespace liosam::frontend {
namespace {

// Below this slerp angle (half the rotation between the samples; IMU samples 5 ms apart
// turning at up to 4 rad/s) a normalized lerp is used: it departs from slerp by at most
// 3.2e-8 rad of rotation (1.6 um at 50 m) and needs no sin/cos per point.
constexpr double kNlerpMaxAngle = 0.01;
constexpr double kMaxSegmentAngle = 0.5;  // rad per constant-velocity sample segment

/// Position of t on segment k of `times` (extrapolating at both ends).
std::size_t segmentOf(const std::vector<double>& times, double t) {
  const auto it = std::upper_bound(times.begin(), times.end(), t);
  const std::ptrdiff_t k = (it - times.begin()) - 1;
  return static_cast<std::size_t>(std::clamp<std::ptrdiff_t>(k, 0, times.size() - 2));
}

/// slerp(q0, q1, a) for the segment's angle (extrapolates for a outside [0, 1]); one
/// sin/cos pair: sin((1 - a) angle) = sin(angle) cos(a angle) - cos(angle) sin(a angle).
/// Normalized lerp for small angles (kNlerpMaxAngle).
Quat slerpWithAngle(const Quat& q0, const Quat& q1, double angle, double inv_sin, double cot,
                    double a) {
  if (angle < kNlerpMaxAngle) {
    return Quat(q0.coeffs() + a * (q1.coeffs() - q0.coeffs())).normalized();
  }
  const double s = std::sin(a * angle);
  const double c = std::cos(a * angle);
  return Quat((c - cot * s) * q0.coeffs() + (s * inv_sin) * q1.coeffs());
}

/// Half the angle between unit quaternions on the same hemisphere (the slerp angle).
double slerpAngle(const Quat& q0, const Quat& q1) {
  return std::acos(std::clamp(q0.coeffs().dot(q1.coeffs()), -1.0, 1.0));
}

/// Interpolated (extrapolated outside [t_k, t_k+1]) sample of a sequence of poses.
Pose poseAt(const std::vector<double>& t, const std::vector<Quat>& q,
            const std::vector<Vec3>& p, double time) {
  const std::size_t k = segmentOf(t, time);
  const double a = (time - t[k]) / (t[k + 1] - t[k]);
  Quat q1 = q[k + 1];
  if (q[k].coeffs().dot(q1.coeffs()) < 0.0) q1.coeffs() = -q1.coeffs();
  const double angle = slerpAngle(q[k], q1);
  const double inv_sin = angle < kNlerpMaxAngle ? 0.0 : 1.0 / std::sin(angle);
  const double cot = angle < kNlerpMaxAngle ? 0.0 : std::cos(angle) * inv_sin;
  Pose pose = Pose::Identity();
  pose.linear() = slerpWithAngle(q[k], q1, angle, inv_sin, cot, a).toRotationMatrix();
  pose.translation() = p[k] + a * (p[k + 1] - p[k]);
  return pose;
}

/// Fills q, p (hemisphere-aligned), angle and inv_sin from poses T_lidarEnd_imu.
void setSamples(ScanMotion* motion, const std::vector<Pose>& poses) {
  for (const Pose& pose : poses) {
    Quat q(pose.rotation());
    if (!motion->q.empty() && motion->q.back().coeffs().dot(q.coeffs()) < 0.0) {
      q.coeffs() = -q.coeffs();
    }
    motion->q.push_back(q.normalized());
    motion->p.push_back(pose.translation());
  }
  for (std::size_t k = 0; k + 1 < motion->q.size(); ++k) {
    const double angle = slerpAngle(motion->q[k], motion->q[k + 1]);
    motion->angle.push_back(angle);
    const double inv_sin = angle < kNlerpMaxAngle ? 0.0 : 1.0 / std::sin(angle);
    motion->inv_sin.push_back(inv_sin);
    motion->cot.push_back(angle < kNlerpMaxAngle ? 0.0 : std::cos(angle) * inv_sin);
  }
}

bool usable(const Trajectory& trajectory) {
  if (trajectory.size() < 2) return false;
  for (std::size_t k = 0; k < trajectory.size(); ++k) {
    if (!std::isfinite(trajectory[k].t) || !trajectory[k].pose.matrix().allFinite()) return false;
    if (k > 0 && !(trajectory[k].t > trajectory[k - 1].t)) return false;
  }
  return true;
}

}  // namespace

ConstantVelocity constantVelocityFromPoses(const StampedPose& older, const StampedPose& newer) {
  ConstantVelocity twist;
  const double dt = newer.t - older.t;
  if (!(dt > 0.0)) return twist;
  const Mat3 R_older_newer = older.pose.rotation().transpose() * newer.pose.rotation();
  twist.angular_velocity = so3::log(Quat(R_older_newer)) / dt;
  twist.linear_velocity =
      newer.pose.rotation().transpose() * (newer.pose.translation() - older.pose.translation()) / dt;
  return twist;
}

std::optional<ScanMotion> motionFromTrajectory(const Trajectory& T_world_imu,
                                               const Pose& T_imu_lidar, double stamp,
                                               double scan_first, double scan_last,
                                               double max_extrapolation) {
  if (!usable(T_world_imu)) return std::nullopt;
  std::vector<double> t;
  std::vector<Quat> q;
  std::vector<Vec3> p;
  for (const StampedPose& s : T_world_imu) {
    t.push_back(s.t - stamp);
    q.emplace_back(s.pose.rotation());
    p.push_back(s.pose.translation());
  }
  if (t.front() > scan_first + max_extrapolation || t.back() < scan_last - max_extrapolation) {
    return std::nullopt;
  }
  // Keep the samples that bracket the scan; end points exactly at the scan's first and
  // last time (interpolated, or extrapolated within the tolerance).
  const Pose T_world_lidar_end = poseAt(t, q, p, scan_last) * T_imu_lidar;
  const Pose T_end_world = T_world_lidar_end.inverse();
  ScanMotion motion;
  motion.T_imu_lidar = T_imu_lidar;
  std::vector<Pose> poses;
  motion.t.push_back(scan_first);
  poses.push_back(T_end_world * poseAt(t, q, p, scan_first));
  for (std::size_t k = 0; k < t.size(); ++k) {
    if (t[k] <= scan_first || t[k] >= scan_last) continue;
    Pose sample = Pose::Identity();
    sample.linear() = q[k].toRotationMatrix();
    sample.translation() = p[k];
    motion.t.push_back(t[k]);
    poses.push_back(T_end_world * sample);
  }
  if (scan_last > scan_first) {
    motion.t.push_back(scan_last);
    poses.push_back(T_imu_lidar.inverse());
  } else {  // a scan at a single instant: a degenerate second sample keeps segments valid
    motion.t.push_back(scan_first + 1e-6);
    poses.push_back(poses.front());
  }
  setSamples(&motion, poses);
  return motion;
}

ScanMotion motionFromConstantVelocity(const ConstantVelocity& twist, const Pose& T_imu_lidar,
                                      double scan_first, double scan_last) {
  ScanMotion motion;
  motion.T_imu_lidar = T_imu_lidar;
  const double span = std::max(scan_last - scan_first, 1e-6);
  const int segments = std::max(
      1, static_cast<int>(std::ceil(twist.angular_velocity.norm() * span / kMaxSegmentAngle)));
  const Pose T_lidar_imu = T_imu_lidar.inverse();
  std::vector<Pose> poses;
  for (int i = 0; i <= segments; ++i) {
    const double time = scan_first + span * i / segments;
    const double dt = time - scan_last;
    Pose T_end_imu = Pose::Identity();
    T_end_imu.linear() = so3::exp(Vec3(twist.angular_velocity * dt)).toRotationMatrix();
    T_end_imu.translation() = twist.linear_velocity * dt;
    motion.t.push_back(time);
    poses.push_back(T_lidar_imu * T_end_imu);
  }
  setSamples(&motion, poses);
  return motion;
}

Pose lidarEndFromLidarAt(const ScanMotion& motion, double t) {
  return poseAt(motion.t, motion.q, motion.p, t) * motion.T_imu_lidar;
}

Eigen::Vector3d toScanEnd(const ScanMotion& motion, double t, const Eigen::Vector3d& p_lidar) {
  const std::size_t k = segmentOf(motion.t, t);
  const double a = (t - motion.t[k]) / (motion.t[k + 1] - motion.t[k]);
  const Quat q = slerpWithAngle(motion.q[k], motion.q[k + 1], motion.angle[k],
                                motion.inv_sin[k], motion.cot[k], a);
  const Vec3 p = motion.p[k] + a * (motion.p[k + 1] - motion.p[k]);
  return q * (motion.T_imu_lidar * p_lidar) + p;
}

}  // namespace liosam::frontend
