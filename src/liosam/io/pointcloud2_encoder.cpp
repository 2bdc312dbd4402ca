#include "liosam/io/pointcloud2_encoder.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <vector>

#include "liosam/io/ros_time.hpp"

namespace liosam::io {
namespace {

using sensor_msgs::PointField;

PointField makeField(const std::string& name, std::uint32_t offset, std::uint8_t datatype) {
  PointField f;
  f.name = name;
  f.offset = offset;
  f.datatype = datatype;
  f.count = 1;
  return f;
}

struct LayoutSpec {
  std::vector<PointField> fields;
  std::uint32_t point_step = 0;
  bool needs_ring = false;
  bool needs_time = false;
};

LayoutSpec layoutSpec(CloudLayout layout) {
  switch (layout) {
    case CloudLayout::Velodyne:
      return {{makeField("x", 0, PointField::FLOAT32), makeField("y", 4, PointField::FLOAT32),
               makeField("z", 8, PointField::FLOAT32),
               makeField("intensity", 12, PointField::FLOAT32),
               makeField("ring", 16, PointField::UINT16),
               makeField("time", 18, PointField::FLOAT32)},
              22, true, true};
    case CloudLayout::Ouster:
      return {{makeField("x", 0, PointField::FLOAT32), makeField("y", 4, PointField::FLOAT32),
               makeField("z", 8, PointField::FLOAT32),
               makeField("intensity", 16, PointField::FLOAT32),
               makeField("t", 20, PointField::UINT32),
               makeField("reflectivity", 24, PointField::UINT16),
               makeField("ring", 26, PointField::UINT8),
               makeField("ambient", 28, PointField::UINT16),
               makeField("range", 32, PointField::UINT32)},
              48, true, true};
    case CloudLayout::Hesai:
      return {{makeField("x", 0, PointField::FLOAT32), makeField("y", 4, PointField::FLOAT32),
               makeField("z", 8, PointField::FLOAT32),
               makeField("intensity", 16, PointField::FLOAT32),
               makeField("timestamp", 24, PointField::FLOAT64),
               makeField("ring", 32, PointField::UINT16)},
              48, true, true};
    case CloudLayout::XYZI:
      return {{makeField("x", 0, PointField::FLOAT32), makeField("y", 4, PointField::FLOAT32),
               makeField("z", 8, PointField::FLOAT32),
               makeField("intensity", 16, PointField::FLOAT32)},
              32, false, false};
  }
  throw std::invalid_argument("unknown CloudLayout");
}

template <typename T>
void put(std::uint8_t* dst, T value) {
  std::memcpy(dst, &value, sizeof(T));
}

template <typename T>
T checkedInteger(double value, const char* what, CloudLayout layout) {
  if (!(value >= 0.0 && value <= static_cast<double>(std::numeric_limits<T>::max()))) {
    throw std::invalid_argument(std::string("encodeCloud(") + toString(layout) + "): " + what +
                                " " + std::to_string(value) + " does not fit the field type");
  }
  return static_cast<T>(std::llround(value));
}

void encodePoint(const LidarPoint& p, double stamp, CloudLayout layout, std::uint8_t* dst) {
  put<float>(dst + 0, p.x);
  put<float>(dst + 4, p.y);
  put<float>(dst + 8, p.z);
  switch (layout) {
    case CloudLayout::Velodyne:
      put<float>(dst + 12, p.intensity);
      put<std::uint16_t>(dst + 16, checkedInteger<std::uint16_t>(p.ring, "ring", layout));
      put<float>(dst + 18, p.time);
      break;
    case CloudLayout::Ouster: {
      const double range_mm = 1000.0 * std::sqrt(double(p.x) * p.x + double(p.y) * p.y +
                                                 double(p.z) * p.z);
      put<float>(dst + 16, p.intensity);
      put<std::uint32_t>(dst + 20, checkedInteger<std::uint32_t>(p.time * 1e9, "time (ns)", layout));
      const double reflectivity = std::isfinite(p.intensity) ? p.intensity : 0.0;
      put<std::uint16_t>(dst + 24, static_cast<std::uint16_t>(
                                       std::fmin(std::fmax(reflectivity, 0.0), 65535.0)));
      put<std::uint8_t>(dst + 26, checkedInteger<std::uint8_t>(p.ring, "ring", layout));
      put<std::uint16_t>(dst + 28, 0);
      put<std::uint32_t>(dst + 32, std::isfinite(range_mm) && range_mm < 4.0e9
                                       ? static_cast<std::uint32_t>(std::llround(range_mm))
                                       : 0u);
      break;
    }
    case CloudLayout::Hesai:
      put<float>(dst + 16, p.intensity);
      put<double>(dst + 24, stamp + static_cast<double>(p.time));
      put<std::uint16_t>(dst + 32, checkedInteger<std::uint16_t>(p.ring, "ring", layout));
      break;
    case CloudLayout::XYZI:
      put<float>(dst + 16, p.intensity);
      break;
  }
}

}  // namespace

const char* toString(CloudLayout layout) {
  switch (layout) {
    case CloudLayout::Velodyne: return "Velodyne";
    case CloudLayout::Ouster: return "Ouster";
    case CloudLayout::Hesai: return "Hesai";
    case CloudLayout::XYZI: return "XYZI";
  }
  return "unknown";
}

sensor_msgs::PointCloud2 encodeCloud(const LidarScan& scan, CloudLayout layout,
                                     const std::string& frame_id) {
  const LayoutSpec spec = layoutSpec(layout);
  if ((spec.needs_ring && !scan.has_ring) || (spec.needs_time && !scan.has_time)) {
    throw std::invalid_argument(std::string("encodeCloud(") + toString(layout) +
                                "): the layout needs per-point ring and time, the scan has " +
                                (scan.has_ring ? "ring" : "no ring") + " and " +
                                (scan.has_time ? "time" : "no time"));
  }
  if (scan.points.size() > std::numeric_limits<std::uint32_t>::max() / spec.point_step) {
    throw std::invalid_argument(std::string("encodeCloud(") + toString(layout) + "): " +
                                std::to_string(scan.points.size()) +
                                " points exceed PointCloud2's uint32 row_step");
  }
  sensor_msgs::PointCloud2 msg;
  msg.header.stamp = toRosTime(scan.stamp);
  msg.header.frame_id = frame_id;
  msg.height = 1;
  msg.width = static_cast<std::uint32_t>(scan.points.size());
  msg.fields = spec.fields;
  msg.is_bigendian = false;
  msg.point_step = spec.point_step;
  msg.row_step = msg.width * spec.point_step;
  msg.data.assign(static_cast<std::size_t>(msg.row_step), 0);
  msg.is_dense = true;
  for (std::size_t i = 0; i < scan.points.size(); ++i) {
    const LidarPoint& p = scan.points[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) msg.is_dense = false;
    encodePoint(p, scan.stamp, layout, msg.data.data() + i * spec.point_step);
  }
  return msg;
}

}  // namespace liosam::io
