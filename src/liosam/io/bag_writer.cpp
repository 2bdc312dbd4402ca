#include "liosam/io/bag_writer.hpp"

#include <algorithm>
#include <exception>

#include <nav_msgs/Odometry.h>
#include <rosbag/bag.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/NavSatFix.h>

#include "liosam/io/ros_time.hpp"

namespace liosam::io {
namespace {

// Diagonal variances written with every IMU message (a consumer reads its own noise model).
constexpr double kOrientationVariance = 1e-4;      // rad^2
constexpr double kAngularVelocityVariance = 1e-6;  // (rad/s)^2
constexpr double kAccelerationVariance = 1e-4;     // (m/s^2)^2
// Orientation is meaningless in a GPS odometry message: mark it with a huge variance.
constexpr double kUnknownRotationVariance = 1e6;  // rad^2

void setDiagonal(boost::array<double, 9>& m, double value) {
  std::fill(m.begin(), m.end(), 0.0);
  m[0] = m[4] = m[8] = value;
}

}  // namespace

struct BagWriter::Impl {
  std::string path;
  rosbag::Bag bag;
  bool open = false;

  template <typename Msg>
  void write(const std::string& topic, double stamp, const Msg& msg,
             std::optional<double> record_time) {
    if (!open) throw BagError("bag '" + path + "' is closed; cannot write to '" + topic + "'");
    const ros::Time when = record_time ? stampOf(topic, *record_time) : msg.header.stamp;
    try {
      const ros::Time record = std::max(when, ros::TIME_MIN);
      bag.write(topic, record, msg);
    } catch (const std::exception& e) {
      throw BagError("cannot write '" + topic + "' at t=" + std::to_string(stamp) + " to bag '" +
                     path + "': " + e.what());
    }
  }

  ros::Time stampOf(const std::string& topic, double t) const {
    try {
      return toRosTime(t);
    } catch (const std::out_of_range& e) {
      throw BagError("bag '" + path + "', topic '" + topic + "': " + e.what());
    }
  }
};

BagWriter::BagWriter(const std::string& path) : impl_(std::make_unique<Impl>()) {
  impl_->path = path;
  try {
    impl_->bag.open(path, rosbag::bagmode::Write);
  } catch (const std::exception& e) {
    throw BagError("cannot create bag '" + path + "': " + e.what());
  }
  impl_->open = true;
}

BagWriter::~BagWriter() {
  try {
    close();
  } catch (const std::exception&) {
    // A destructor must not throw; close() reports the error to callers who ask.
  }
}

void BagWriter::close() {
  if (!impl_->open) return;
  impl_->open = false;
  try {
    impl_->bag.close();
  } catch (const std::exception& e) {
    throw BagError("cannot close bag '" + impl_->path + "': " + e.what());
  }
}

void BagWriter::writeImu(const std::string& topic, const ImuSample& s,
                         const std::string& frame_id, std::optional<double> record_time) {
  sensor_msgs::Imu msg;
  msg.header.stamp = impl_->stampOf(topic, s.t);
  msg.header.frame_id = frame_id;
  if (s.orientation) {
    msg.orientation.x = s.orientation->x();
    msg.orientation.y = s.orientation->y();
    msg.orientation.z = s.orientation->z();
    msg.orientation.w = s.orientation->w();
    setDiagonal(msg.orientation_covariance, kOrientationVariance);
  } else {
    msg.orientation.x = msg.orientation.y = msg.orientation.z = msg.orientation.w = 0.0;
    std::fill(msg.orientation_covariance.begin(), msg.orientation_covariance.end(), 0.0);
    msg.orientation_covariance[0] = -1.0;
  }
  msg.angular_velocity.x = s.gyro.x();
  msg.angular_velocity.y = s.gyro.y();
  msg.angular_velocity.z = s.gyro.z();
  setDiagonal(msg.angular_velocity_covariance, kAngularVelocityVariance);
  msg.linear_acceleration.x = s.acc.x();
  msg.linear_acceleration.y = s.acc.y();
  msg.linear_acceleration.z = s.acc.z();
  setDiagonal(msg.linear_acceleration_covariance, kAccelerationVariance);
  impl_->write(topic, s.t, msg, record_time);
}

void BagWriter::writeCloud(const std::string& topic, const LidarScan& scan, CloudLayout layout,
                           std::optional<double> record_time) {
  impl_->stampOf(topic, scan.stamp);  // range check with the topic in the message
  sensor_msgs::PointCloud2 msg;
  try {
    msg = encodeCloud(scan, layout, scan.frame_id.empty() ? "lidar" : scan.frame_id);
  } catch (const std::exception& e) {
    throw BagError("bag '" + impl_->path + "', topic '" + topic + "' at t=" +
                   std::to_string(scan.stamp) + ": " + e.what());
  }
  impl_->write(topic, scan.stamp, msg, record_time);
}

void BagWriter::writeNavSatFix(const std::string& topic, const GpsFix& fix,
                               const std::string& frame_id, std::optional<double> record_time) {
  if (fix.kind != GpsFix::Kind::Geodetic) {
    throw BagError("bag '" + impl_->path + "', topic '" + topic +
                   "': NavSatFix needs a Kind::Geodetic fix (use writeGpsOdometry)");
  }
  sensor_msgs::NavSatFix msg;
  msg.header.stamp = impl_->stampOf(topic, fix.t);
  msg.header.frame_id = frame_id;
  msg.status.status = static_cast<std::int8_t>(fix.status);
  msg.status.service = sensor_msgs::NavSatStatus::SERVICE_GPS;
  msg.latitude = fix.value.x();
  msg.longitude = fix.value.y();
  msg.altitude = fix.value.z();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) msg.position_covariance[3 * r + c] = fix.covariance(r, c);
  }
  msg.position_covariance_type = sensor_msgs::NavSatFix::COVARIANCE_TYPE_KNOWN;
  impl_->write(topic, fix.t, msg, record_time);
}

void BagWriter::writeGpsOdometry(const std::string& topic, const GpsFix& fix,
                                 std::optional<double> record_time) {
  if (fix.kind != GpsFix::Kind::Local) {
    throw BagError("bag '" + impl_->path + "', topic '" + topic +
                   "': GPS odometry needs a Kind::Local fix (use writeNavSatFix)");
  }
  nav_msgs::Odometry msg;
  msg.header.stamp = impl_->stampOf(topic, fix.t);
  msg.header.frame_id = "odom";
  msg.pose.pose.position.x = fix.value.x();
  msg.pose.pose.position.y = fix.value.y();
  msg.pose.pose.position.z = fix.value.z();
  msg.pose.pose.orientation.w = 1.0;
  std::fill(msg.pose.covariance.begin(), msg.pose.covariance.end(), 0.0);
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) msg.pose.covariance[6 * r + c] = fix.covariance(r, c);
  }
  for (int i = 3; i < 6; ++i) msg.pose.covariance[6 * i + i] = kUnknownRotationVariance;
  impl_->write(topic, fix.t, msg, record_time);
}

}  // namespace liosam::io
