#include "liosam/io/fuzz_cloud_bytes.hpp"

#include <algorithm>
#include <cmath>

#include "liosam/io/pointcloud2_decoder.hpp"

namespace liosam::io {
namespace {

// Reads the input front to back; past the end every byte is zero.
class ByteReader {
 public:
  ByteReader(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  std::uint8_t u8() { return pos_ < size_ ? data_[pos_++] : 0; }
  std::uint32_t u16() { return u8() | (std::uint32_t{u8()} << 8); }
  std::uint32_t u32() { return u16() | (u16() << 16); }
  std::vector<std::uint8_t> rest() const {
    return pos_ < size_ ? std::vector<std::uint8_t>(data_ + pos_, data_ + size_)
                        : std::vector<std::uint8_t>{};
  }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
};

}  // namespace

const std::vector<std::string>& fuzzFieldNames() {
  static const std::vector<std::string> names = {
      "x",    "y",       "z", "intensity", "reflectivity", "ring",   "channel",
      "line", "time",    "t", "timestamp", "offset_time",  "ambient", "range"};
  return names;
}

sensor_msgs::PointCloud2 cloudFromFuzzBytes(const std::uint8_t* data, std::size_t size) {
  ByteReader in(data, size);
  sensor_msgs::PointCloud2 msg;
  const std::uint8_t flags = in.u8();
  msg.is_bigendian = flags & 1;
  msg.is_dense = (flags >> 1) & 1;
  const std::size_t n_fields = in.u8() % 16;
  const auto& names = fuzzFieldNames();
  for (std::size_t i = 0; i < n_fields; ++i) {
    sensor_msgs::PointField f;
    f.name = names[in.u8() % names.size()];
    f.offset = in.u8();
    f.datatype = in.u8();
    f.count = in.u8();
    msg.fields.push_back(f);
  }
  msg.height = in.u8() % 8;
  msg.width = in.u16() % 4096;
  msg.point_step = in.u8();
  const auto pad = static_cast<std::int8_t>(in.u8());
  const std::int64_t row_step = std::int64_t{msg.width} * msg.point_step + pad;
  msg.row_step = static_cast<std::uint32_t>(std::max<std::int64_t>(0, row_step));
  msg.header.stamp.sec = in.u32();
  msg.header.stamp.nsec = 0;
  msg.data = in.rest();
  return msg;
}

std::vector<std::uint8_t> fuzzBytesFromCloud(const sensor_msgs::PointCloud2& msg) {
  std::vector<std::uint8_t> out;
  const auto put16 = [&](std::uint32_t v) {
    out.push_back(v & 0xFF);
    out.push_back((v >> 8) & 0xFF);
  };
  out.push_back(static_cast<std::uint8_t>((msg.is_bigendian ? 1 : 0) | (msg.is_dense ? 2 : 0)));
  out.push_back(static_cast<std::uint8_t>(msg.fields.size()));
  const auto& names = fuzzFieldNames();
  for (const auto& f : msg.fields) {
    const auto id = std::find(names.begin(), names.end(), f.name) - names.begin();
    out.push_back(static_cast<std::uint8_t>(id));
    out.push_back(static_cast<std::uint8_t>(f.offset));
    out.push_back(f.datatype);
    out.push_back(static_cast<std::uint8_t>(f.count));
  }
  out.push_back(static_cast<std::uint8_t>(msg.height));
  put16(msg.width);
  out.push_back(static_cast<std::uint8_t>(msg.point_step));
  out.push_back(static_cast<std::uint8_t>(msg.row_step - msg.width * msg.point_step));
  put16(msg.header.stamp.sec & 0xFFFF);
  put16(msg.header.stamp.sec >> 16);
  out.insert(out.end(), msg.data.begin(), msg.data.end());
  return out;
}

FuzzOutcome runFuzzInput(const std::uint8_t* data, std::size_t size) {
  const sensor_msgs::PointCloud2 msg = cloudFromFuzzBytes(data, size);
  FuzzOutcome outcome;
  DecodedCloud cloud;
  try {
    cloud = decodeCloud(msg, "/fuzz");
  } catch (const DecodeError&) {
    return outcome;
  }
  outcome.decoded = true;
  const std::size_t in = std::size_t{msg.width} * msg.height;
  outcome.consistent = cloud.stats.points_in == in &&
                       cloud.scan.points.size() + cloud.stats.dropped_nonfinite == in;
  for (const LidarPoint& p : cloud.scan.points) {
    const bool time_ok = cloud.scan.has_time ? std::isfinite(p.time) : std::isnan(p.time);
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z) || !time_ok ||
        !std::isfinite(p.intensity) || (!cloud.scan.has_ring && p.ring != -1)) {
      outcome.consistent = false;
    }
  }
  return outcome;
}

}  // namespace liosam::io
