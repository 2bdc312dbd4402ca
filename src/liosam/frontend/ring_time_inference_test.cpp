#include "liosam/frontend/ring_time_inference.hpp"

#include <algorithm>
#include <random>

#include <gtest/gtest.h>

#include "liosam/frontend/test_scene.hpp"

namespace liosam::frontend {
namespace {

constexpr double kColumnPeriod = 0.1 / 1800;

LidarScan staticRoomScan(bool ring_major = false) {
  return test::spinScan(test::Room{}, test::vlp16Layout(), [](double) { return Pose::Identity(); },
                        100.0, ring_major);
}

LidarScan stripped(LidarScan scan) {
  for (auto& p : scan.points) {
    p.ring = -1;
    p.time = 0.f;
  }
  scan.has_ring = scan.has_time = false;
  return scan;
}

/// Share of points whose inferred ring equals the truth and time is within one column.
double agreement(const LidarScan& truth, const std::vector<LidarPoint>& inferred) {
  std::size_t ok = 0;
  for (std::size_t i = 0; i < truth.points.size(); ++i) {
    ok += truth.points[i].ring == inferred[i].ring &&
          std::abs(truth.points[i].time - inferred[i].time) <= kColumnPeriod;
  }
  return static_cast<double>(ok) / truth.points.size();
}

LidarConfig config(LidarType type, int n_scan) {
  LidarConfig c;
  c.type = type;
  c.n_scan = n_scan;
  return c;
}

TEST(WrapAngle, MapsIntoMinusPiToPi) {
  EXPECT_NEAR(wrapAngle(3.0 * M_PI), M_PI, 1e-12);
  EXPECT_NEAR(wrapAngle(-M_PI), M_PI, 1e-12);
  EXPECT_NEAR(wrapAngle(-0.5), -0.5, 1e-12);
  EXPECT_NEAR(wrapAngle(2.0 * M_PI + 0.25), 0.25, 1e-12);
}

TEST(InferRings, FromTheScansOwnElevationsWithoutASensorTable) {
  const LidarScan truth = staticRoomScan();
  std::vector<LidarPoint> points = stripped(truth).points;
  const RingInference info = inferRings(points, config(LidarType::Ouster, 16));
  EXPECT_EQ(info.source, RingInference::Source::ScanData);
  EXPECT_EQ(info.beams, 16);
  for (std::size_t i = 0; i < points.size(); ++i) ASSERT_EQ(points[i].ring, truth.points[i].ring);
}

TEST(InferRings, SensorTableWhenBeamsAreMissingFromTheScan) {
  LidarScan truth = staticRoomScan();
  std::vector<LidarPoint> kept;
  for (const auto& p : truth.points) {
    if (p.ring < 13) kept.push_back(p);  // the top three beams see only sky
  }
  truth.points = kept;
  std::vector<LidarPoint> points = stripped(truth).points;
  EXPECT_EQ(inferRings(points, config(LidarType::Velodyne, 16)).source,
            RingInference::Source::SensorTable);
  for (std::size_t i = 0; i < points.size(); ++i) ASSERT_EQ(points[i].ring, truth.points[i].ring);
  // Without a sensor table the visible beams are numbered from the bottom up.
  points = stripped(truth).points;
  EXPECT_EQ(inferRings(points, config(LidarType::Hesai, 16)).beams, 13);
  for (std::size_t i = 0; i < points.size(); ++i) ASSERT_EQ(points[i].ring, truth.points[i].ring);
}

TEST(InferTimes, FromFiringOrderColumnByColumnOrRingByRing) {
  for (bool ring_major : {false, true}) {
    const LidarScan truth = staticRoomScan(ring_major);
    std::vector<LidarPoint> points = stripped(truth).points;
    inferRings(points, config(LidarType::Velodyne, 16));
    const TimeInference info = inferTimesFromAzimuth(points, config(LidarType::Velodyne, 16));
    EXPECT_TRUE(info.firing_order);
    EXPECT_EQ(info.spin, -1);
    EXPECT_NEAR(info.start_azimuth, M_PI, 1e-6);
    EXPECT_GE(agreement(truth, points), 0.999) << "ring_major " << ring_major;
  }
}

TEST(InferTimes, ReadsACounterClockwiseSpinAndAnotherStartFromTheOrder) {
  LidarScan truth = staticRoomScan();
  // Mirror y: the same sweep seen by a head spinning counter-clockwise from azimuth -pi.
  for (auto& p : truth.points) p.y = -p.y;
  std::vector<LidarPoint> points = truth.points;
  for (auto& p : points) p.time = 0.f;
  const TimeInference info = inferTimesFromAzimuth(points, config(LidarType::Velodyne, 16));
  EXPECT_TRUE(info.firing_order);
  EXPECT_EQ(info.spin, 1);
  EXPECT_GE(agreement(truth, points), 0.999);
}

TEST(InferTimes, UnsortedPointsAssumeTheStandardClockwiseSpinFromBehind) {
  LidarScan truth = staticRoomScan();
  std::mt19937 rng(11);
  std::shuffle(truth.points.begin(), truth.points.end(), rng);
  std::vector<LidarPoint> points = stripped(truth).points;
  inferRings(points, config(LidarType::Velodyne, 16));
  const TimeInference info = inferTimesFromAzimuth(points, config(LidarType::Velodyne, 16));
  EXPECT_FALSE(info.firing_order);
  EXPECT_GE(agreement(truth, points), 0.999);
}

TEST(InferTimes, LivoxOrderSpreadsOverTheScanPeriod) {
  std::vector<LidarPoint> points(4);
  inferTimesFromOrder(points, 0.1);
  EXPECT_FLOAT_EQ(points[0].time, 0.f);
  EXPECT_FLOAT_EQ(points[2].time, 0.05f);
  EXPECT_FLOAT_EQ(points[3].time, 0.075f);
}

}  // namespace
}  // namespace liosam::frontend
