#pragma once
// One rosbag record -> SensorData, by the record's datatype.
#include <optional>
#include <string>

#include "liosam/io/pointcloud2_decoder.hpp"
#include "liosam/io/sensor_message.hpp"

namespace rosbag {
class MessageInstance;
}

namespace liosam::io {

/// sensor_msgs/PointCloud2, sensor_msgs/Imu, sensor_msgs/NavSatFix or nav_msgs/Odometry.
bool isSupportedType(const std::string& datatype);
/// The supported datatypes, comma separated, for error messages.
std::string supportedTypes();

struct BagMessage {
  std::optional<SensorData> data;  // empty: the content is unusable, see `problem`
  std::string problem;             // names topic and time
  DecodeStats cloud;               // for PointCloud2 records
};

/// Decodes a record of a supported type. Throws BagError when it cannot be deserialized (the
/// definition differs from ours); rosbag/ROS exceptions on corrupt bytes pass through.
BagMessage decodeBagMessage(const rosbag::MessageInstance& m, double unknown_gps_variance);

}  // namespace liosam::io
