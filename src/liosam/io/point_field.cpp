#include "liosam/io/point_field.hpp"

namespace liosam::io {
using sensor_msgs::PointField;

std::size_t datatypeSize(std::uint8_t datatype) {
  switch (datatype) {
    case PointField::INT8:
    case PointField::UINT8: return 1;
    case PointField::INT16:
    case PointField::UINT16: return 2;
    case PointField::INT32:
    case PointField::UINT32:
    case PointField::FLOAT32: return 4;
    case PointField::FLOAT64: return 8;
    default: return 0;
  }
}

const char* datatypeName(std::uint8_t datatype) {
  switch (datatype) {
    case PointField::INT8: return "INT8";
    case PointField::UINT8: return "UINT8";
    case PointField::INT16: return "INT16";
    case PointField::UINT16: return "UINT16";
    case PointField::INT32: return "INT32";
    case PointField::UINT32: return "UINT32";
    case PointField::FLOAT32: return "FLOAT32";
    case PointField::FLOAT64: return "FLOAT64";
    default: return "unknown";
  }
}

std::optional<FieldSlot> findField(const std::vector<sensor_msgs::PointField>& fields,
                                   const std::vector<std::string>& names) {
  for (const std::string& name : names) {
    for (const sensor_msgs::PointField& f : fields) {
      if (f.name == name) return FieldSlot{f.name, f.offset, f.datatype};
    }
  }
  return std::nullopt;
}

}  // namespace liosam::io
