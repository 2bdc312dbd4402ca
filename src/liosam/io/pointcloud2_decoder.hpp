#pragma once
// sensor_msgs/PointCloud2 -> LidarScan, driven by the message's field table (never a fixed
// struct), so clouds from Velodyne, Ouster, Hesai, Livox, Robosense and PCL all decode.
//   x, y, z       FLOAT32 or FLOAT64 (required)
//   intensity     "intensity", else "reflectivity"; any numeric type; optional (0 when absent)
//   ring          "ring", else "channel", else "line"; any numeric type; optional
//   time          "time", else "t", else "timestamp", else "offset_time"; any numeric type;
//                 unit and relative/absolute as in point_time.hpp; optional
// Organized clouds (height > 1) are read row by row; row_step padding, point_step larger than
// the fields, and big-endian data are handled. Points with a non-finite x/y/z/time are
// dropped and counted, whatever is_dense says. Never reads outside msg.data.
#include <cstddef>
#include <stdexcept>
#include <string>

#include <sensor_msgs/PointCloud2.h>

#include "liosam/core/types.hpp"
#include "liosam/io/point_time.hpp"

namespace liosam::io {

/// A cloud that cannot be decoded; the message names the topic and stamp.
struct DecodeError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct DecodeStats {
  std::size_t points_in = 0;          // width * height
  std::size_t dropped_nonfinite = 0;  // NaN/Inf in x, y, z or time
  std::size_t invalid_ring = 0;       // ring value negative, fractional-out-of-range or NaN: -1
  PointTimeRule time_rule;            // how the time field was read (kind None: no field)
};

struct DecodedCloud {
  LidarScan scan;
  DecodeStats stats;
};

/// Decodes `msg`; `topic` is only used in error messages. Throws DecodeError for a cloud
/// without x/y/z, with a field outside point_step, an unknown field datatype, row_step smaller
/// than width * point_step, or data shorter than row_step * height.
DecodedCloud decodeCloud(const sensor_msgs::PointCloud2& msg, const std::string& topic);

}  // namespace liosam::io
