#include "liosam/io/bag_message.hpp"

#include <fmt/format.h>
#include <nav_msgs/Odometry.h>
#include <rosbag/message_instance.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/NavSatFix.h>
#include <sensor_msgs/PointCloud2.h>

#include "liosam/io/bag_error.hpp"
#include "liosam/io/ros_conversions.hpp"

namespace liosam::io {
namespace {

constexpr const char* kPointCloud2 = "sensor_msgs/PointCloud2";
constexpr const char* kImu = "sensor_msgs/Imu";
constexpr const char* kNavSatFix = "sensor_msgs/NavSatFix";
constexpr const char* kOdometry = "nav_msgs/Odometry";

template <typename Msg>
boost::shared_ptr<Msg> instantiate(const rosbag::MessageInstance& m) {
  auto msg = m.instantiate<Msg>();
  if (!msg) {
    throw BagError(fmt::format("topic '{}', t={:.6f}: cannot deserialize {} (md5 {} differs from "
                               "the definition this program was built with)",
                               m.getTopic(), m.getTime().toSec(), m.getDataType(), m.getMD5Sum()));
  }
  return msg;
}

template <typename T>
BagMessage fromOptional(std::optional<T> value, const rosbag::MessageInstance& m) {
  BagMessage out;
  if (value) {
    out.data = std::move(*value);
  } else {
    out.problem = fmt::format("topic '{}' t={:.6f}: {} with non-finite values", m.getTopic(),
                              m.getTime().toSec(), m.getDataType());
  }
  return out;
}

}  // namespace

bool isSupportedType(const std::string& datatype) {
  return datatype == kPointCloud2 || datatype == kImu || datatype == kNavSatFix ||
         datatype == kOdometry;
}

std::string supportedTypes() {
  return fmt::format("{}, {}, {}, {}", kPointCloud2, kImu, kNavSatFix, kOdometry);
}

BagMessage decodeBagMessage(const rosbag::MessageInstance& m, double unknown_gps_variance) {
  const std::string& type = m.getDataType();
  if (type == kPointCloud2) {
    BagMessage out;
    try {
      DecodedCloud cloud = decodeCloud(*instantiate<sensor_msgs::PointCloud2>(m), m.getTopic());
      out.cloud = cloud.stats;
      out.data = std::move(cloud.scan);
    } catch (const DecodeError& e) {
      out.problem = e.what();
    }
    return out;
  }
  if (type == kImu) return fromOptional(toImuSample(*instantiate<sensor_msgs::Imu>(m)), m);
  if (type == kNavSatFix) {
    return fromOptional(toGpsFix(*instantiate<sensor_msgs::NavSatFix>(m), unknown_gps_variance),
                        m);
  }
  if (type == kOdometry) {
    return fromOptional(toGpsFix(*instantiate<nav_msgs::Odometry>(m), unknown_gps_variance), m);
  }
  throw BagError(fmt::format("topic '{}': unsupported type {}", m.getTopic(), type));
}

}  // namespace liosam::io
