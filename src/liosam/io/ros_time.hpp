#pragma once
// Conversions between our double seconds and ROS1 time stamps (uint32 sec + uint32 nsec).
#include <ros/time.h>

namespace liosam::io {

/// Rounds `t` (seconds) to the nearest nanosecond. Throws std::out_of_range for a value that a
/// ROS1 stamp cannot hold (negative, non-finite, or beyond 2^32 s).
ros::Time toRosTime(double t);

/// Seconds as a double (sec + 1e-9 nsec).
inline double toSeconds(const ros::Time& t) { return t.toSec(); }

}  // namespace liosam::io
