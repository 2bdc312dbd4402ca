#pragma once
// Streams sensor data out of a ROS1 bag (rosbag_storage, no ROS master needed).
//
//   BagReader reader("run.bag");
//   reader.selectTopics({"points_raw", "imu_raw", "odometry/gps"});
//   while (auto m = reader.next()) { ... m->data is an ImuSample, LidarScan or GpsFix ... }
//
// Messages are decoded by type (sensor_msgs/PointCloud2, sensor_msgs/Imu,
// sensor_msgs/NavSatFix, nav_msgs/Odometry) and delivered in HEADER-stamp order across topics
// through a ReorderBuffer (default window 1 s: a message is held until one stamped 1 s later
// has been read). Only the bag index, one chunk and the window are in memory.
// Robustness: a message with unusable content (non-finite IMU/GPS values, an undecodable
// cloud) is skipped with a warning and counted; a header stamp of zero (driver never set it)
// is replaced by the record time and counted; a topic whose own stamps go backwards is warned
// about and counted, and its messages delivered (restored to stamp order by the window). When
// two messages of a topic in a row are more than max_rewind behind the topic's newest stamp,
// its clock stepped back: they and the following ones are skipped until the stamps pass the
// newest again (a single late message is still delivered). A message stamped more than
// max_ahead later, relative to its record (arrival) time, than both the topic's previous
// message and its newest delivered one (a stamp in the future) is skipped too. Both are
// warned about and counted.
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "liosam/io/bag_error.hpp"
#include "liosam/io/sensor_message.hpp"

namespace liosam::io {

struct TopicInfo {
  std::string name;
  std::string type;          // e.g. "sensor_msgs/PointCloud2"
  std::size_t count = 0;
  double first_time = 0.0;   // record times, seconds
  double last_time = 0.0;
};

struct ReaderOptions {
  double reorder_window = 1.0;                 // s
  std::size_t reorder_max_bytes = 512u << 20;  // bound on the messages held for reordering
  bool skip_bad_messages = true;               // false: an unusable message throws BagError
  double unknown_gps_variance = 4.0;           // m^2, for fixes without a usable covariance
                                               // (runBag: graph::unknownFixVariance)
  double max_rewind = 0.2;                     // s behind the topic's newest stamp
  double max_ahead = 0.5;                      // s of stamp-minus-record-time increase
};

struct ReadStats {
  std::size_t imu = 0, clouds = 0, gps = 0;  // delivered
  std::size_t skipped_bad = 0;  // messages not delivered: unusable, rewound or stamped ahead
  std::size_t rewound = 0;        // skipped: stamp over max_rewind behind the topic's newest
  std::size_t stamped_ahead = 0;  // skipped: stamp jumped over max_ahead past its arrival
  std::size_t backwards_stamps = 0;  // a topic's stamp below the one stored just before it
  std::size_t zero_stamps = 0;               // header stamp 0, record time used instead
  std::size_t late = 0;  // delivered with a stamp below one already delivered (beyond window)
  std::size_t cloud_points_in = 0, cloud_points_dropped = 0, cloud_invalid_ring = 0;
};

class BagReader {
 public:
  /// Opens `path`; throws BagError ("cannot open bag 'x': no such file", "'x' is not a ROS1
  /// bag", "bag 'x' is unindexed/truncated or corrupt: ...").
  explicit BagReader(const std::string& path, ReaderOptions options = {});
  ~BagReader();
  BagReader(const BagReader&) = delete;
  BagReader& operator=(const BagReader&) = delete;

  const std::string& path() const;
  /// Every topic of the bag, sorted by name.
  std::vector<TopicInfo> topics() const;
  /// Whether the bag has `topic` (with or without the leading '/').
  bool hasTopic(const std::string& topic) const;
  /// Record-time span of the whole bag (0, 0 for an empty bag), for progress bars.
  double startTime() const;
  double endTime() const;
  /// Record time of the last message read from the file (startTime() before the first).
  double currentTime() const;

  /// Starts (or restarts) the stream over `requested`, each given with or without leading '/'.
  /// Throws BagError naming the topics the bag has when one is missing, or when a topic's type
  /// is not one of the four supported.
  void selectTopics(const std::vector<std::string>& requested);
  /// The next message in header-stamp order, std::nullopt at the end. Throws BagError on a
  /// corrupt bag (naming file, topic and time), or on an unusable message when
  /// options.skip_bad_messages is false.
  std::optional<SensorMessage> next();

  const ReadStats& stats() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace liosam::io
