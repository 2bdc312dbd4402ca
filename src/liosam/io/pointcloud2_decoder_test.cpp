#include "liosam/io/pointcloud2_decoder.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include <gtest/gtest.h>

#include "liosam/io/pointcloud2_encoder.hpp"

namespace liosam::io {
namespace {

using sensor_msgs::PointField;

LidarScan makeScan(std::size_t n, double stamp) {
  LidarScan scan;
  scan.stamp = stamp;
  scan.frame_id = "velodyne";
  scan.has_ring = scan.has_time = true;
  for (std::size_t i = 0; i < n; ++i) {
    LidarPoint p;
    p.x = 1.f + 0.25f * static_cast<float>(i);
    p.y = -2.f + 0.5f * static_cast<float>(i % 7);
    p.z = 0.125f * static_cast<float>(i % 5);
    p.intensity = static_cast<float>(i % 100);
    p.ring = static_cast<std::int32_t>(i % 16);
    p.time = 1e-4f * static_cast<float>(i);  // multiples of 100 us: exact in ns
    scan.points.push_back(p);
  }
  return scan;
}

void expectSamePoints(const LidarScan& expected, const LidarScan& actual, bool ring, bool time,
                      double time_tol) {
  ASSERT_EQ(expected.points.size(), actual.points.size());
  EXPECT_EQ(actual.has_ring, ring);
  EXPECT_EQ(actual.has_time, time);
  EXPECT_DOUBLE_EQ(actual.stamp, expected.stamp);
  for (std::size_t i = 0; i < expected.points.size(); ++i) {
    const LidarPoint& e = expected.points[i];
    const LidarPoint& a = actual.points[i];
    EXPECT_EQ(a.x, e.x) << i;
    EXPECT_EQ(a.y, e.y) << i;
    EXPECT_EQ(a.z, e.z) << i;
    EXPECT_EQ(a.intensity, e.intensity) << i;
    EXPECT_EQ(a.ring, ring ? e.ring : -1) << i;
    if (time) {
      EXPECT_NEAR(a.time, e.time, time_tol) << i;
    } else {
      EXPECT_TRUE(std::isnan(a.time)) << i;
    }
  }
}

TEST(PointCloud2Decoder, RoundTripsEveryLayout) {
  const LidarScan scan = makeScan(200, 1700000000.25);
  struct Case {
    CloudLayout layout;
    bool ring, time;
    PointTimeKind kind;
    double tol;
  };
  for (const Case& c : {Case{CloudLayout::Velodyne, true, true, PointTimeKind::Relative, 0.0},
                        Case{CloudLayout::Ouster, true, true, PointTimeKind::Relative, 1e-9},
                        Case{CloudLayout::Hesai, true, true, PointTimeKind::Absolute, 1e-6},
                        Case{CloudLayout::XYZI, false, false, PointTimeKind::None, 0.0}}) {
    SCOPED_TRACE(toString(c.layout));
    const sensor_msgs::PointCloud2 msg = encodeCloud(scan, c.layout, "velodyne");
    const DecodedCloud out = decodeCloud(msg, "/points");
    EXPECT_EQ(out.scan.frame_id, "velodyne");
    EXPECT_EQ(out.stats.points_in, scan.points.size());
    EXPECT_EQ(out.stats.dropped_nonfinite, 0u);
    EXPECT_EQ(out.stats.time_rule.kind, c.kind);
    expectSamePoints(scan, out.scan, c.ring, c.time, c.tol);
  }
}

TEST(PointCloud2Decoder, OusterReadsUint32NanosecondsAndUint8Ring) {
  const sensor_msgs::PointCloud2 msg = encodeCloud(makeScan(20, 50.0), CloudLayout::Ouster, "os");
  const DecodedCloud out = decodeCloud(msg, "/os_cloud_node/points");
  EXPECT_EQ(out.stats.time_rule.unit, 1e-9);
  EXPECT_EQ(out.scan.points[19].ring, 3);
  EXPECT_NEAR(out.scan.points[19].time, 19e-4, 1e-9);
}

// Builds a cloud by hand: one FLOAT64 x/y/z, an INT16 "reflectivity", a UINT8 "channel" and an
// INT32 "offset_time" in ns, padded points and rows, in the requested byte order.
sensor_msgs::PointCloud2 handMadeCloud(bool big_endian, std::uint32_t height, std::uint32_t width) {
  sensor_msgs::PointCloud2 msg;
  msg.header.stamp = ros::Time(10, 0);
  msg.height = height;
  msg.width = width;
  msg.is_bigendian = big_endian;
  const auto field = [](const char* name, std::uint32_t offset, std::uint8_t type) {
    PointField f;
    f.name = name;
    f.offset = offset;
    f.datatype = type;
    f.count = 1;
    return f;
  };
  msg.fields = {field("x", 0, PointField::FLOAT64), field("y", 8, PointField::FLOAT64),
                field("z", 16, PointField::FLOAT64), field("reflectivity", 24, PointField::INT16),
                field("channel", 26, PointField::UINT8),
                field("offset_time", 28, PointField::INT32)};
  msg.point_step = 40;                         // 8 bytes of padding after the fields
  msg.row_step = width * msg.point_step + 12;  // 12 bytes of padding after each row
  msg.data.assign(std::size_t{msg.row_step} * height, 0xAB);
  const auto put = [&](std::size_t at, const void* value, std::size_t size) {
    std::uint8_t bytes[8];
    std::memcpy(bytes, value, size);
    if (big_endian) std::reverse(bytes, bytes + size);
    std::memcpy(msg.data.data() + at, bytes, size);
  };
  for (std::uint32_t r = 0; r < height; ++r) {
    for (std::uint32_t c = 0; c < width; ++c) {
      const std::size_t base = std::size_t{r} * msg.row_step + std::size_t{c} * msg.point_step;
      const double x = r + 0.5 * c, y = -1.0 * c, z = 0.25;
      const std::int16_t refl = static_cast<std::int16_t>(-3 + c);
      const std::uint8_t ring = static_cast<std::uint8_t>(r);
      const std::int32_t t_ns = static_cast<std::int32_t>(1000 * (r * width + c));
      put(base + 0, &x, 8);
      put(base + 8, &y, 8);
      put(base + 16, &z, 8);
      put(base + 24, &refl, 2);
      put(base + 26, &ring, 1);
      put(base + 28, &t_ns, 4);
    }
  }
  return msg;
}

TEST(PointCloud2Decoder, BigEndianMatchesLittleEndian) {
  const DecodedCloud little = decodeCloud(handMadeCloud(false, 4, 5), "/p");
  const DecodedCloud big = decodeCloud(handMadeCloud(true, 4, 5), "/p");
  ASSERT_EQ(little.scan.points.size(), 20u);
  expectSamePoints(little.scan, big.scan, true, true, 0.0);
  const LidarPoint& p = big.scan.points[2 * 5 + 3];  // row 2, column 3
  EXPECT_EQ(p.x, 3.5f);
  EXPECT_EQ(p.y, -3.f);
  EXPECT_EQ(p.intensity, 0.f);
  EXPECT_EQ(p.ring, 2);
  EXPECT_NEAR(p.time, 13e-6, 1e-12);
  EXPECT_EQ(big.stats.time_rule.kind, PointTimeKind::Relative);
}

TEST(PointCloud2Decoder, OrganizedCloudDropsAndCountsNonFinitePoints) {
  LidarScan scan = makeScan(16 * 8, 20.0);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  scan.points[3].x = nan;
  scan.points[40].z = inf;
  scan.points[77].time = nan;
  sensor_msgs::PointCloud2 msg = encodeCloud(scan, CloudLayout::Velodyne, "v");
  EXPECT_FALSE(msg.is_dense);
  msg.height = 16;
  msg.width = 8;
  msg.row_step = 8 * msg.point_step;
  const DecodedCloud out = decodeCloud(msg, "/p");
  EXPECT_EQ(out.stats.points_in, 128u);
  EXPECT_EQ(out.stats.dropped_nonfinite, 3u);
  ASSERT_EQ(out.scan.points.size(), 125u);
  EXPECT_EQ(out.scan.points[3].x, scan.points[4].x);  // row-major order kept
  EXPECT_EQ(out.scan.points.back().x, scan.points.back().x);
}

TEST(PointCloud2Decoder, AbsoluteTimestampsBecomeRelative) {
  // Hesai stamps the sweep start; simulated bags start near zero, real ones at the epoch.
  for (double stamp : {0.05, 12.0, 1700000123.5}) {
    SCOPED_TRACE(stamp);
    const LidarScan scan = makeScan(100, stamp);
    const DecodedCloud out = decodeCloud(encodeCloud(scan, CloudLayout::Hesai, "h"), "/hesai");
    EXPECT_EQ(out.stats.time_rule.kind, PointTimeKind::Absolute);
    expectSamePoints(scan, out.scan, true, true, 1e-6);
  }
}

// FLOAT32 time fields that are not offsets within the sweep go through the general rules
// (the decoder's shortcut for Velodyne's relative float seconds does not apply to them).
TEST(PointCloud2Decoder, Float32TimesBeyondTheSweepFollowTheGeneralRules) {
  LidarScan late = makeScan(100, 12.0);
  for (auto& p : late.points) p.time += 2.0f;  // 2-2.01 s after the stamp: rule 3, relative
  DecodedCloud out = decodeCloud(encodeCloud(late, CloudLayout::Velodyne, "v"), "/v");
  EXPECT_EQ(out.stats.time_rule.kind, PointTimeKind::Relative);
  expectSamePoints(late, out.scan, true, true, 0.0);

  LidarScan absolute = makeScan(100, 12.0);
  for (auto& p : absolute.points) p.time += 12.0f;  // absolute seconds, named "timestamp"
  sensor_msgs::PointCloud2 msg = encodeCloud(absolute, CloudLayout::Velodyne, "v");
  for (auto& f : msg.fields) {
    if (f.name == "time") f.name = "timestamp";
  }
  out = decodeCloud(msg, "/v");
  EXPECT_EQ(out.stats.time_rule.kind, PointTimeKind::Absolute);
  expectSamePoints(makeScan(100, 12.0), out.scan, true, true, 2e-6);  // float at 12 s
}

TEST(PointTimeRule, DetectsUnitsAndReference) {
  const double stamp = 1700000000.0;
  // Velodyne float seconds, relative.
  PointTimeRule r = choosePointTimeRule({0.0, 0.05, 0.099}, "time", true, stamp);
  EXPECT_EQ(r.kind, PointTimeKind::Relative);
  EXPECT_EQ(r.unit, 1.0);
  // Ouster / Livox integer nanoseconds, relative.
  r = choosePointTimeRule({0.0, 5e7, 9.9e7}, "t", false, stamp);
  EXPECT_EQ(r.kind, PointTimeKind::Relative);
  EXPECT_EQ(r.unit, 1e-9);
  // livox_ros_driver2: float64 "timestamp" holding absolute nanoseconds.
  r = choosePointTimeRule({stamp * 1e9, stamp * 1e9 + 5e7}, "timestamp", true, stamp);
  EXPECT_EQ(r.kind, PointTimeKind::Absolute);
  EXPECT_EQ(r.unit, 1e-9);
  EXPECT_NEAR(r.toRelative(stamp * 1e9 + 5e7, stamp), 0.05, 1e-6);
  // Absolute microseconds in an integer field.
  r = choosePointTimeRule({stamp * 1e6 + 10}, "time", false, stamp);
  EXPECT_EQ(r.kind, PointTimeKind::Absolute);
  EXPECT_EQ(r.unit, 1e-6);
  // Offsets larger than a sweep but not epoch-like stay relative (rule 3).
  r = choosePointTimeRule({0.0, 3.0}, "time", true, stamp);
  EXPECT_EQ(r.kind, PointTimeKind::Relative);
  // "timestamp" holding small relative offsets far from the stamp stays relative.
  r = choosePointTimeRule({0.0, 0.1}, "timestamp", true, stamp);
  EXPECT_EQ(r.kind, PointTimeKind::Relative);
  // Epoch seconds far from the stamp (unsynchronized clocks) are absolute (rule 3).
  r = choosePointTimeRule({stamp + 50.0}, "time", true, stamp);
  EXPECT_EQ(r.kind, PointTimeKind::Absolute);
  EXPECT_NEAR(r.toRelative(stamp + 50.0, stamp), 50.0, 1e-6);
}

sensor_msgs::PointCloud2 validVelodyne() {
  return encodeCloud(makeScan(10, 5.0), CloudLayout::Velodyne, "v");
}

void expectDecodeError(const sensor_msgs::PointCloud2& msg, const std::string& needle) {
  try {
    decodeCloud(msg, "/points_raw");
    ADD_FAILURE() << "no DecodeError, expected one mentioning '" << needle << "'";
  } catch (const DecodeError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(needle), std::string::npos) << what;
    EXPECT_NE(what.find("/points_raw"), std::string::npos) << what;
    EXPECT_NE(what.find("5.000000"), std::string::npos) << what;
  }
}

TEST(PointCloud2Decoder, RejectsCloudsWithoutXyzOrWithInconsistentSizes) {
  sensor_msgs::PointCloud2 msg = validVelodyne();
  msg.fields.erase(msg.fields.begin() + 1);  // no y
  expectDecodeError(msg, "no 'y' field");

  msg = validVelodyne();
  msg.fields[2].datatype = PointField::INT16;
  expectDecodeError(msg, "'z' is INT16");

  msg = validVelodyne();
  msg.data.resize(msg.data.size() - 1);
  expectDecodeError(msg, "data has");

  msg = validVelodyne();
  msg.row_step -= 1;
  expectDecodeError(msg, "row_step");

  msg = validVelodyne();
  msg.height = 2;  // claims twice the rows the data holds
  expectDecodeError(msg, "data has");

  msg = validVelodyne();
  msg.fields[5].offset = 20;  // time float32 would end at 24 > point_step 22
  expectDecodeError(msg, "beyond point_step");

  msg = validVelodyne();
  msg.fields[4].count = 4;  // ring uint16 x4 ends at 24
  expectDecodeError(msg, "beyond point_step");

  msg = validVelodyne();
  msg.fields[3].datatype = 9;
  expectDecodeError(msg, "unknown datatype");

  msg = validVelodyne();
  msg.point_step = 0;
  expectDecodeError(msg, "beyond point_step");
}

TEST(PointCloud2Decoder, EmptyCloudIsValid) {
  sensor_msgs::PointCloud2 msg = encodeCloud(makeScan(0, 5.0), CloudLayout::Ouster, "os");
  const DecodedCloud out = decodeCloud(msg, "/p");
  EXPECT_TRUE(out.scan.points.empty());
  EXPECT_TRUE(out.scan.has_time);
  EXPECT_EQ(out.stats.points_in, 0u);
}

TEST(PointCloud2Decoder, InvalidRingValuesBecomeMinusOneAndAreCounted) {
  LidarScan scan = makeScan(4, 5.0);
  sensor_msgs::PointCloud2 msg = encodeCloud(scan, CloudLayout::XYZI, "v");
  msg.fields[3].name = "ring";  // the float32 intensity slot read as a ring
  std::vector<float> rings = {2.f, -1.f, std::numeric_limits<float>::quiet_NaN(), 70000.f};
  for (std::size_t i = 0; i < rings.size(); ++i) {
    std::memcpy(msg.data.data() + i * msg.point_step + 16, &rings[i], 4);
  }
  const DecodedCloud out = decodeCloud(msg, "/p");
  ASSERT_EQ(out.scan.points.size(), 4u);
  EXPECT_EQ(out.scan.points[0].ring, 2);
  EXPECT_EQ(out.scan.points[1].ring, -1);
  EXPECT_EQ(out.scan.points[2].ring, -1);
  EXPECT_EQ(out.scan.points[3].ring, -1);
  EXPECT_EQ(out.stats.invalid_ring, 3u);
  EXPECT_EQ(out.scan.points[0].intensity, 0.f);  // no intensity field left
}

}  // namespace
}  // namespace liosam::io
