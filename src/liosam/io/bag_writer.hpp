#pragma once
// Writes sensor data into a ROS1 bag (rosbag_storage, no ROS master needed), e.g. for the
// simulator. Every message's record time equals its header stamp unless `record_time` is
// given (a time of 0 is recorded at 1 ns, the smallest time rosbag accepts); a record time
// apart from the stamp models a message that arrived late or a sensor clock that jumped.
// Topics are stored as given.
#include <memory>
#include <optional>
#include <string>

#include "liosam/core/types.hpp"
#include "liosam/io/bag_error.hpp"
#include "liosam/io/pointcloud2_encoder.hpp"

namespace liosam::io {

class BagWriter {
 public:
  /// Creates (overwrites) the bag at `path`; throws BagError naming the path.
  explicit BagWriter(const std::string& path);
  ~BagWriter();  // closes; errors on close are swallowed (call close() to see them)
  BagWriter(const BagWriter&) = delete;
  BagWriter& operator=(const BagWriter&) = delete;

  /// sensor_msgs/Imu. Without an orientation the quaternion is all zeros and
  /// orientation_covariance[0] = -1 (the ROS convention for "no orientation").
  void writeImu(const std::string& topic, const ImuSample& s,
                const std::string& frame_id = "imu_link",
                std::optional<double> record_time = std::nullopt);
  /// sensor_msgs/PointCloud2 in `layout` (see pointcloud2_encoder.hpp); frame_id is
  /// scan.frame_id, or "lidar" when that is empty.
  void writeCloud(const std::string& topic, const LidarScan& scan, CloudLayout layout,
                  std::optional<double> record_time = std::nullopt);
  /// sensor_msgs/NavSatFix from a Kind::Geodetic fix (covariance type KNOWN).
  void writeNavSatFix(const std::string& topic, const GpsFix& fix,
                      const std::string& frame_id = "gps",
                      std::optional<double> record_time = std::nullopt);
  /// nav_msgs/Odometry (as robot_localization's odometry/gps) from a Kind::Local fix: position
  /// in pose.pose.position, fix covariance in the xyz block of pose.covariance.
  void writeGpsOdometry(const std::string& topic, const GpsFix& fix,
                        std::optional<double> record_time = std::nullopt);
  /// Writes the index and closes the file; further writes throw BagError.
  void close();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace liosam::io
