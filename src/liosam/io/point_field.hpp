#pragma once
// Reading one numeric value of a sensor_msgs/PointField out of a PointCloud2 point.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <sensor_msgs/PointField.h>

namespace liosam::io {

/// Where one field sits inside a point and how it is stored.
struct FieldSlot {
  std::string name;
  std::uint32_t offset = 0;
  std::uint8_t datatype = 0;  // sensor_msgs::PointField::INT8 ... FLOAT64
};

/// Bytes of one element of `datatype`, 0 for a datatype that is not one of the eight ROS types.
std::size_t datatypeSize(std::uint8_t datatype);
const char* datatypeName(std::uint8_t datatype);
inline bool isFloating(std::uint8_t datatype) {
  return datatype == sensor_msgs::PointField::FLOAT32 ||
         datatype == sensor_msgs::PointField::FLOAT64;
}

/// The first field whose name is one of `names` (tried in that order), if any.
std::optional<FieldSlot> findField(const std::vector<sensor_msgs::PointField>& fields,
                                   const std::vector<std::string>& names);

/// The value at `point + slot.offset` as a double, byte-swapped when `swap` is set. The caller
/// guarantees the bytes are in bounds and the datatype is valid.
double readField(const std::uint8_t* point, const FieldSlot& slot, bool swap);

}  // namespace liosam::io
