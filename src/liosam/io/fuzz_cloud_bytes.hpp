#pragma once
// The byte format the PointCloud2 fuzzer feeds the decoder, shared by the libFuzzer entry point
// (fuzz_pointcloud2.cpp) and the replay test. Every byte string is a valid input:
//   [0]      flags: bit 0 is_bigendian, bit 1 is_dense
//   [1]      number of fields (mod 16)
//   4 bytes per field: name id (index into fuzzFieldNames(), wraps), offset, datatype, count
//   [+0]     height (mod 8)    [+1..2] width, little-endian (mod 4096)    [+3] point_step
//   [+4]     row_step - width*point_step, signed (may make row_step too small)
//   [+5..8]  stamp seconds, little-endian
//   the rest: the data bytes
// Missing bytes read as zero.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <sensor_msgs/PointCloud2.h>

namespace liosam::io {

const std::vector<std::string>& fuzzFieldNames();

sensor_msgs::PointCloud2 cloudFromFuzzBytes(const std::uint8_t* data, std::size_t size);

/// The inverse for clouds that the format can express (field names from the list, offsets,
/// point_step and padding below 256, width below 4096): used to seed mutations.
std::vector<std::uint8_t> fuzzBytesFromCloud(const sensor_msgs::PointCloud2& msg);

struct FuzzOutcome {
  bool decoded = false;     // false: DecodeError (a clean rejection)
  bool consistent = true;   // false: the decoder broke one of its promises
};

/// Decodes the input and checks the result: every point finite, kept + dropped = points in.
FuzzOutcome runFuzzInput(const std::uint8_t* data, std::size_t size);

}  // namespace liosam::io
