#include "liosam/io/ros_conversions.hpp"

#include <cmath>

namespace liosam::io {
namespace {

bool usableCovariance(const Mat3& c) {
  return c.allFinite() && c(0, 0) > 0.0 && c(1, 1) > 0.0 && c(2, 2) > 0.0;
}

Mat3 orUnknown(const Mat3& c, double unknown_variance) {
  return usableCovariance(c) ? c : Mat3(Vec3::Constant(unknown_variance).asDiagonal());
}

}  // namespace

std::optional<ImuSample> toImuSample(const sensor_msgs::Imu& msg) {
  ImuSample s;
  s.t = msg.header.stamp.toSec();
  s.gyro = Vec3(msg.angular_velocity.x, msg.angular_velocity.y, msg.angular_velocity.z);
  s.acc = Vec3(msg.linear_acceleration.x, msg.linear_acceleration.y, msg.linear_acceleration.z);
  if (!s.gyro.allFinite() || !s.acc.allFinite()) return std::nullopt;
  const Quat q(msg.orientation.w, msg.orientation.x, msg.orientation.y, msg.orientation.z);
  if (msg.orientation_covariance[0] != -1.0 && q.coeffs().allFinite() &&
      std::fabs(q.norm() - 1.0) < 0.1) {
    s.orientation = q.normalized();
  }
  return s;
}

std::optional<GpsFix> toGpsFix(const sensor_msgs::NavSatFix& msg, double unknown_variance) {
  GpsFix fix;
  fix.t = msg.header.stamp.toSec();
  fix.kind = GpsFix::Kind::Geodetic;
  fix.value = Vec3(msg.latitude, msg.longitude, msg.altitude);
  if (!fix.value.allFinite()) return std::nullopt;
  const int status = msg.status.status;
  fix.status = (status >= -1 && status <= 2) ? static_cast<GpsFix::Status>(status)
                                             : GpsFix::Status::NoFix;
  Mat3 c = Mat3::Zero();
  for (int r = 0; r < 3; ++r) {
    for (int k = 0; k < 3; ++k) c(r, k) = msg.position_covariance[3 * r + k];
  }
  switch (msg.position_covariance_type) {
    case sensor_msgs::NavSatFix::COVARIANCE_TYPE_KNOWN:
      break;
    case sensor_msgs::NavSatFix::COVARIANCE_TYPE_APPROXIMATED:
    case sensor_msgs::NavSatFix::COVARIANCE_TYPE_DIAGONAL_KNOWN:
      c = Mat3(c.diagonal().asDiagonal());
      break;
    default:
      c = Mat3::Zero();  // unknown
  }
  fix.covariance = orUnknown(c, unknown_variance);
  return fix;
}

std::optional<GpsFix> toGpsFix(const nav_msgs::Odometry& msg, double unknown_variance) {
  GpsFix fix;
  fix.t = msg.header.stamp.toSec();
  fix.kind = GpsFix::Kind::Local;
  fix.status = GpsFix::Status::Fix;
  const auto& p = msg.pose.pose.position;
  fix.value = Vec3(p.x, p.y, p.z);
  if (!fix.value.allFinite()) return std::nullopt;
  Mat3 c;
  for (int r = 0; r < 3; ++r) {
    for (int k = 0; k < 3; ++k) c(r, k) = msg.pose.covariance[6 * r + k];
  }
  fix.covariance = orUnknown(c, unknown_variance);
  return fix;
}

}  // namespace liosam::io
