#pragma once
// LidarScan -> sensor_msgs/PointCloud2 in the byte layouts real drivers publish, for the
// simulator and for tests of the decoder. All layouts are little-endian, unorganized
// (height 1), and mark is_dense false when a point has a non-finite coordinate.
#include <string>

#include <sensor_msgs/PointCloud2.h>

#include "liosam/core/types.hpp"

namespace liosam::io {

enum class CloudLayout {
  /// velodyne_pointcloud (PointXYZIRT, packed): x y z intensity float32 @0 4 8 12,
  /// ring uint16 @16, time float32 @18 (s after the stamp); point_step 22.
  Velodyne,
  /// ouster_ros (legacy PCL point, 16-byte aligned): x y z float32 @0 4 8, 4 bytes padding,
  /// intensity float32 @16, t uint32 @20 (ns after the stamp), reflectivity uint16 @24,
  /// ring uint8 @26, ambient uint16 @28, range uint32 @32 (mm); point_step 48.
  Ouster,
  /// Hesai (PCL point, aligned): x y z intensity float32 @0 4 8 16, timestamp float64 @24
  /// (ABSOLUTE seconds = stamp + time), ring uint16 @32; point_step 48.
  Hesai,
  /// pcl::PointXYZI: x y z float32 @0 4 8, intensity float32 @16; point_step 32. No ring, no time.
  XYZI,
};

const char* toString(CloudLayout layout);

/// Encodes `scan` (header stamp = scan.stamp) in `layout`. Layouts with ring/time require the
/// scan to have them: throws std::invalid_argument otherwise, or when a ring or time does not
/// fit the layout's field type (e.g. a negative time in Ouster's uint32 ns).
sensor_msgs::PointCloud2 encodeCloud(const LidarScan& scan, CloudLayout layout,
                                     const std::string& frame_id);

}  // namespace liosam::io
