#pragma once
// The GPS topic in either type LIO-SAM users publish on it: nav_msgs/Odometry (LIO-SAM's
// "odometry/gps", from robot_localization's navsat_transform) or sensor_msgs/NavSatFix (a
// receiver's driver), decided per publisher. The node subscribes with AnyMessage, which takes
// roscpp's "any type" contract (MD5 sum and datatype "*": the publisher's type is then in
// the connection header) and keeps the serialized bytes for decodeGps.
#include <algorithm>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <ros/message_traits.h>
#include <ros/serialization.h>

#include "liosam/core/types.hpp"

namespace liosam::node {

struct AnyMessage {
  std::vector<std::uint8_t> bytes;  // the message as serialized by its publisher
};

/// The fix in `msg` of ROS type `type` (e.g. "nav_msgs/Odometry"), converted as `liosam run` converts it
/// (io/ros_conversions.hpp); nullopt when it has non-finite values (the caller counts it).
/// Throws std::invalid_argument naming the type when it is neither of the two, and
/// ros::serialization's exception when the bytes do not hold that type.
std::optional<GpsFix> decodeGps(const AnyMessage& msg, const std::string& type,
                                double unknown_variance);

}  // namespace liosam::node

namespace ros {
namespace message_traits {

template <>
struct MD5Sum<liosam::node::AnyMessage> {
  static const char* value() { return "*"; }
  static const char* value(const liosam::node::AnyMessage&) { return value(); }
};

template <>
struct DataType<liosam::node::AnyMessage> {
  static const char* value() { return "*"; }
  static const char* value(const liosam::node::AnyMessage&) { return value(); }
};

template <>
struct Definition<liosam::node::AnyMessage> {
  static const char* value() { return ""; }
  static const char* value(const liosam::node::AnyMessage&) { return value(); }
};

}  // namespace message_traits

namespace serialization {

template <>
struct Serializer<liosam::node::AnyMessage> {
  template <typename Stream>
  static void write(Stream& stream, const liosam::node::AnyMessage& m) {
    std::copy(m.bytes.begin(), m.bytes.end(), stream.advance(static_cast<uint32_t>(m.bytes.size())));
  }
  template <typename Stream>
  static void read(Stream& stream, liosam::node::AnyMessage& m) {
    const uint32_t length = stream.getLength();
    const uint8_t* data = stream.advance(length);
    m.bytes.assign(data, data + length);
  }
  static uint32_t serializedLength(const liosam::node::AnyMessage& m) {
    return static_cast<uint32_t>(m.bytes.size());
  }
};

}  // namespace serialization
}  // namespace ros
