#include "liosam/io/pointcloud2_decoder.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include <fmt/format.h>

#include "liosam/io/point_field.hpp"

namespace liosam::io {
namespace {

constexpr double kMaxRing = 65535.0;

struct Slots {
  FieldSlot x, y, z;
  std::optional<FieldSlot> intensity, ring, time;
};

[[noreturn]] void fail(const sensor_msgs::PointCloud2& msg, const std::string& topic,
                       const std::string& what) {
  throw DecodeError(fmt::format("topic '{}' stamp {:.6f}: PointCloud2 {}", topic,
                                msg.header.stamp.toSec(), what));
}

std::string fieldList(const sensor_msgs::PointCloud2& msg) {
  std::string names;
  for (const auto& f : msg.fields) names += (names.empty() ? "" : ",") + f.name;
  return names.empty() ? "none" : names;
}

// Every field must have one of the eight ROS datatypes and lie inside point_step.
void checkFieldTable(const sensor_msgs::PointCloud2& msg, const std::string& topic) {
  for (const sensor_msgs::PointField& f : msg.fields) {
    const std::size_t size = datatypeSize(f.datatype);
    if (size == 0) {
      fail(msg, topic, fmt::format("field '{}' has unknown datatype {}", f.name, f.datatype));
    }
    const std::uint64_t count = f.count == 0 ? 1 : f.count;
    const std::uint64_t end = std::uint64_t{f.offset} + size * count;
    if (end > msg.point_step) {
      fail(msg, topic, fmt::format("field '{}' (offset {}, {} x {}) lies beyond point_step {}",
                                   f.name, f.offset, count, datatypeName(f.datatype),
                                   msg.point_step));
    }
  }
}

Slots findSlots(const sensor_msgs::PointCloud2& msg, const std::string& topic) {
  Slots s;
  FieldSlot* xyz[3] = {&s.x, &s.y, &s.z};
  const char* names[3] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i) {
    const std::optional<FieldSlot> slot = findField(msg.fields, {names[i]});
    if (!slot) {
      fail(msg, topic, fmt::format("has no '{}' field (fields: {})", names[i], fieldList(msg)));
    }
    if (!isFloating(slot->datatype)) {
      fail(msg, topic, fmt::format("field '{}' is {}, expected FLOAT32 or FLOAT64", names[i],
                                   datatypeName(slot->datatype)));
    }
    *xyz[i] = *slot;
  }
  s.intensity = findField(msg.fields, {"intensity", "reflectivity"});
  s.ring = findField(msg.fields, {"ring", "channel", "line"});
  s.time = findField(msg.fields, {"time", "t", "timestamp", "offset_time"});
  return s;
}

void checkSizes(const sensor_msgs::PointCloud2& msg, const std::string& topic) {
  const std::uint64_t min_row = std::uint64_t{msg.width} * msg.point_step;
  if (msg.row_step < min_row) {
    fail(msg, topic, fmt::format("row_step {} < width {} x point_step {}", msg.row_step,
                                 msg.width, msg.point_step));
  }
  const std::uint64_t needed = std::uint64_t{msg.row_step} * msg.height;
  if (msg.data.size() < needed) {
    fail(msg, topic, fmt::format("data has {} bytes < row_step {} x height {}", msg.data.size(),
                                 msg.row_step, msg.height));
  }
}

std::int32_t ringIndex(double value, DecodeStats& stats) {
  const double rounded = std::round(value);
  if (!(rounded >= 0.0 && rounded <= kMaxRing)) {
    ++stats.invalid_ring;
    return -1;
  }
  return static_cast<std::int32_t>(rounded);
}

}  // namespace

DecodedCloud decodeCloud(const sensor_msgs::PointCloud2& msg, const std::string& topic) {
  checkFieldTable(msg, topic);
  const Slots slots = findSlots(msg, topic);
  checkSizes(msg, topic);

  DecodedCloud out;
  LidarScan& scan = out.scan;
  DecodeStats& stats = out.stats;
  scan.stamp = msg.header.stamp.toSec();
  scan.frame_id = msg.header.frame_id;
  scan.has_ring = slots.ring.has_value();
  scan.has_time = slots.time.has_value();
  stats.points_in = std::size_t{msg.width} * msg.height;
  scan.points.reserve(stats.points_in);

  const bool swap = msg.is_bigendian != 0;
  const float no_time = std::numeric_limits<float>::quiet_NaN();
  // A FLOAT32 time (Velodyne's seconds since the stamp) is kept in the point as read: float
  // holds it exactly, and when it is an offset within the sweep (point_time.hpp, rule 1) it
  // is already the relative time, so the second pass below is skipped
  // (pointcloud2_benchmark, Velodyne layout: 0.37 -> 0.26 ms per cloud).
  const bool float_time = scan.has_time && slots.time->datatype == sensor_msgs::PointField::FLOAT32;
  double max_abs_time = 0.0;
  std::vector<double> raw_time;
  if (scan.has_time && !float_time) raw_time.reserve(stats.points_in);
  for (std::uint32_t row = 0; row < msg.height; ++row) {
    const std::uint8_t* row_start = msg.data.data() + std::size_t{row} * msg.row_step;
    for (std::uint32_t col = 0; col < msg.width; ++col) {
      const std::uint8_t* point = row_start + std::size_t{col} * msg.point_step;
      LidarPoint p;
      p.x = static_cast<float>(readField(point, slots.x, swap));
      p.y = static_cast<float>(readField(point, slots.y, swap));
      p.z = static_cast<float>(readField(point, slots.z, swap));
      const double t = scan.has_time ? readField(point, *slots.time, swap) : 0.0;
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z) ||
          !std::isfinite(t)) {
        ++stats.dropped_nonfinite;
        continue;
      }
      if (slots.intensity) {
        const auto intensity = static_cast<float>(readField(point, *slots.intensity, swap));
        p.intensity = std::isfinite(intensity) ? intensity : 0.f;
      }
      if (slots.ring) p.ring = ringIndex(readField(point, *slots.ring, swap), stats);
      p.time = no_time;
      if (float_time) {
        p.time = static_cast<float>(t);
        max_abs_time = std::max(max_abs_time, std::abs(t));
      } else if (scan.has_time) {
        raw_time.push_back(t);
      }
      scan.points.push_back(p);
    }
  }
  if (float_time && isSweepOffset(max_abs_time, slots.time->name)) {
    stats.time_rule = {PointTimeKind::Relative, 1.0};
    return out;
  }
  if (float_time) {
    raw_time.reserve(scan.points.size());
    for (const LidarPoint& p : scan.points) raw_time.push_back(p.time);
  }
  if (scan.has_time) {
    stats.time_rule = choosePointTimeRule(raw_time, slots.time->name,
                                          isFloating(slots.time->datatype), scan.stamp);
    // A finite raw value can still overflow float once converted: drop such points too.
    std::size_t kept = 0;
    for (std::size_t i = 0; i < scan.points.size(); ++i) {
      const auto time = static_cast<float>(stats.time_rule.toRelative(raw_time[i], scan.stamp));
      if (!std::isfinite(time)) {
        ++stats.dropped_nonfinite;
        continue;
      }
      scan.points[kept] = scan.points[i];
      scan.points[kept++].time = time;
    }
    scan.points.resize(kept);
  }
  return out;
}

}  // namespace liosam::io
