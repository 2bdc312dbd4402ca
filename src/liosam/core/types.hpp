#pragma once
// The measurements that flow through the pipeline, independent of any ROS type.
// Frames: "imu" is the body frame of the state; "lidar" is the sensor frame of the clouds;
// "world" is gravity-aligned (z up) with its origin at the first estimated pose.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace liosam {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Quat = Eigen::Quaterniond;
using Pose = Eigen::Isometry3d;  // rigid transform; T_a_b maps coordinates in b to a

/// One IMU sample in the IMU's own frame, as the sensor reports it.
struct ImuSample {
  double t = 0.0;               // seconds
  Vec3 gyro = Vec3::Zero();     // rad/s
  Vec3 acc = Vec3::Zero();      // m/s^2, specific force
  std::optional<Quat> orientation;  // world-from-imu, only from 9-axis IMUs
};

/// One lidar return. `time` is seconds after the scan's stamp (NaN when the cloud had none);
/// `ring` is the beam index (-1 when the cloud had none).
struct LidarPoint {
  float x = 0.f, y = 0.f, z = 0.f;
  float intensity = 0.f;
  float time = 0.f;
  std::int32_t ring = -1;
};

/// One lidar sweep as decoded from the sensor message, in the lidar frame.
struct LidarScan {
  double stamp = 0.0;  // seconds; per-point times are relative to it
  std::string frame_id;
  bool has_ring = false;
  bool has_time = false;
  std::vector<LidarPoint> points;
};

/// A GNSS position. Geodetic fixes (NavSatFix) carry lat/lon/alt in `value`; local fixes
/// (nav_msgs/Odometry from robot_localization) carry x/y/z in metres.
struct GpsFix {
  enum class Kind { Geodetic, Local };
  enum class Status { NoFix = -1, Fix = 0, SbasFix = 1, GbasFix = 2 };
  double t = 0.0;
  Kind kind = Kind::Geodetic;
  Status status = Status::Fix;
  Vec3 value = Vec3::Zero();    // (lat deg, lon deg, alt m) or (x, y, z) m
  Mat3 covariance = Mat3::Identity();  // m^2, ENU
};

/// A pose at a time, e.g. a trajectory sample.
struct StampedPose {
  double t = 0.0;
  Pose pose = Pose::Identity();
};

using Trajectory = std::vector<StampedPose>;

}  // namespace liosam
