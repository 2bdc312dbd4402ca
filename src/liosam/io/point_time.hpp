#pragma once
// How a cloud's per-point time field is read: its unit, and whether it is relative to the
// header stamp or absolute. Drivers disagree (Velodyne "time" float32 s relative, Ouster "t"
// uint32 ns relative, Livox "offset_time" uint32 ns relative, Hesai/Robosense "timestamp"
// float64 s absolute, livox_ros_driver2 "timestamp" float64 ns absolute), so the rule looks at
// the values of the whole cloud:
//   native unit: floating-point types are seconds, integer types are nanoseconds;
//   1. all |v| <= 1 s (offsets within one sweep) and the name is not "timestamp" -> relative;
//   2. else, the first unit u of {native, s, ms, us, ns} for which every v*u lies within 1 s
//      of the header stamp -> absolute in u ("timestamp" with a stamp below 1 s lands here);
//   3. else all |v| < 1e6 s -> relative (native unit), otherwise absolute (native unit).
// Non-finite values are ignored when deciding.
#include <string>
#include <vector>

namespace liosam::io {

enum class PointTimeKind { None, Relative, Absolute };

struct PointTimeRule {
  PointTimeKind kind = PointTimeKind::None;
  double unit = 1.0;  // seconds per raw unit

  /// Seconds after `stamp` for a raw value.
  double toRelative(double raw, double stamp) const {
    return kind == PointTimeKind::Absolute ? raw * unit - stamp : raw * unit;
  }
};

/// The rule for raw values `raw` of field `name` (floating-point type or not) in a cloud
/// stamped `stamp` seconds.
PointTimeRule choosePointTimeRule(const std::vector<double>& raw, const std::string& name,
                                  bool floating, double stamp);

/// Rule 1 alone: whether values whose largest magnitude (native unit) is `max_abs` are
/// offsets within the sweep (then the rule is relative in the native unit).
bool isSweepOffset(double max_abs, const std::string& name);

const char* toString(PointTimeKind kind);

}  // namespace liosam::io
