#include "liosam/node/gps_message.hpp"

#include <stdexcept>

#include <nav_msgs/Odometry.h>
#include <sensor_msgs/NavSatFix.h>

#include "liosam/io/ros_conversions.hpp"

namespace liosam::node {
namespace {

template <typename Msg>
Msg deserializeAs(const AnyMessage& msg) {
  Msg out;
  // IStream only reads, whatever its pointer type.
  ros::serialization::IStream stream(const_cast<std::uint8_t*>(msg.bytes.data()),
                                     static_cast<uint32_t>(msg.bytes.size()));
  ros::serialization::deserialize(stream, out);
  return out;
}

}  // namespace

std::optional<GpsFix> decodeGps(const AnyMessage& msg, const std::string& type,
                                double unknown_variance) {
  using ros::message_traits::datatype;
  if (type == datatype<nav_msgs::Odometry>())
    return io::toGpsFix(deserializeAs<nav_msgs::Odometry>(msg), unknown_variance);
  if (type == datatype<sensor_msgs::NavSatFix>())
    return io::toGpsFix(deserializeAs<sensor_msgs::NavSatFix>(msg), unknown_variance);
  throw std::invalid_argument("GPS messages of type '" + type +
                              "' are not supported (nav_msgs/Odometry or sensor_msgs/NavSatFix)");
}

}  // namespace liosam::node
