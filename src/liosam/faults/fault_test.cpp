// Each fault on hand-made records, and one bag rewritten end to end.
#include "liosam/faults/bag_rewrite.hpp"

#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>

#include "liosam/faults/fault.hpp"
#include "liosam/io/bag_reader.hpp"
#include "liosam/io/bag_writer.hpp"

namespace liosam::faults {
namespace {

constexpr double kStart = 100.0;

Record imuAt(double t, double gyro_z = 0.0) {
  ImuSample s;
  s.t = t;
  s.gyro.z() = gyro_z;
  s.acc.z() = 9.8;
  return Record{io::SensorMessage{"imu_raw", s}, t};
}

Record scanAt(double t, int points = 8) {
  LidarScan scan;
  scan.stamp = t;
  for (int i = 0; i < points; ++i) {
    const double a = -M_PI + (i + 0.5) * 2.0 * M_PI / points;
    scan.points.push_back({static_cast<float>(10 * std::cos(a)), static_cast<float>(10 * std::sin(a)), 0.f});
  }
  return Record{io::SensorMessage{"points_raw", scan}, t};
}

Record fixAt(double t) {
  GpsFix fix;
  fix.t = t;
  fix.value = Vec3(45.0, 9.0, 100.0);
  return Record{io::SensorMessage{"gps/fix", fix}, t};
}

const LidarScan& scanIn(const Outcome& o) { return std::get<LidarScan>(o.records.at(0).message.data); }
const GpsFix& fixIn(const Outcome& o) { return std::get<GpsFix>(o.records.at(0).message.data); }

TEST(FaultSpec, ParsesNameAndParameters) {
  const FaultSpec s = parseFaultSpec("imu-gap:at=8,length=0.25");
  EXPECT_EQ(s.name, "imu-gap");
  EXPECT_DOUBLE_EQ(s.number("at", 0.0), 8.0);
  EXPECT_DOUBLE_EQ(s.number("length", 0.0), 0.25);
  EXPECT_DOUBLE_EQ(s.number("other", 3.0), 3.0);
  EXPECT_EQ(parseFaultSpec("drop-scans").params.size(), 0u);
  EXPECT_THROW(parseFaultSpec(":at=1"), std::invalid_argument);
  EXPECT_THROW(parseFaultSpec("imu-gap:at"), std::invalid_argument);
  EXPECT_THROW(parseFaultSpec("imu-gap:at=1,at=2"), std::invalid_argument);
  EXPECT_THROW(parseFaultSpec("imu-gap:at=x").number("at", 0.0), std::invalid_argument);
}

TEST(Faults, UnknownNamesAndParametersAreRefusedByName) {
  try {
    makeFault("imu-gone", kStart);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("imu-gap"), std::string::npos) << e.what();
  }
  EXPECT_THROW(makeFault("imu-gap:lenght=1", kStart), std::invalid_argument);
  EXPECT_THROW(makeFault("drop-scans:every=1", kStart), std::invalid_argument);
  EXPECT_THROW(makeFault("stamp-jump:topic=camera", kStart), std::invalid_argument);
  for (const FaultType& type : faultTypes()) EXPECT_NO_THROW(makeFault(type.name, kStart)) << type.name;
}

TEST(Faults, ImuGapDropsOnlyItsWindow) {
  Fault f = makeFault("imu-gap:at=1,length=0.5", kStart);
  EXPECT_FALSE(f(imuAt(kStart + 0.99)).affected);
  EXPECT_TRUE(f(imuAt(kStart + 1.0)).records.empty());
  EXPECT_TRUE(f(imuAt(kStart + 1.49)).records.empty());
  EXPECT_EQ(f(imuAt(kStart + 1.5)).records.size(), 1u);
  EXPECT_EQ(f(scanAt(kStart + 1.2)).records.size(), 1u);  // other topics pass
}

TEST(Faults, DuplicateReverseAndDelayMoveArrivalNotStamps) {
  Outcome dup = makeFault("imu-duplicate:at=1,length=0.1", kStart)(imuAt(kStart + 1.05));
  ASSERT_EQ(dup.records.size(), 2u);
  EXPECT_EQ(dup.records[0].message.stamp(), dup.records[1].message.stamp());

  Fault reverse = makeFault("imu-reverse:at=1,length=0.1", kStart);
  const Outcome a = reverse(imuAt(kStart + 1.01)), b = reverse(imuAt(kStart + 1.02));
  EXPECT_GT(a.records[0].record_time, b.records[0].record_time);
  EXPECT_DOUBLE_EQ(a.records[0].message.stamp(), kStart + 1.01);

  const Outcome late = makeFault("imu-delay:at=1,length=0.1,delay=2", kStart)(imuAt(kStart + 1.05));
  EXPECT_NEAR(late.records[0].record_time, kStart + 3.05, 1e-9);
  EXPECT_DOUBLE_EQ(late.records[0].message.stamp(), kStart + 1.05);
}

TEST(Faults, GyroSaturationClipsEveryAxis) {
  Fault f = makeFault("gyro-saturation:limit=300", kStart);
  const Outcome o = f(imuAt(kStart, 400.0 * M_PI / 180.0));
  EXPECT_NEAR(std::get<ImuSample>(o.records[0].message.data).gyro.z(), 300.0 * M_PI / 180.0, 1e-12);
  EXPECT_FALSE(f(imuAt(kStart, 1.0)).affected);
}

TEST(Faults, StampJumpMovesStampsOfItsTopicFromItsTime) {
  Fault f = makeFault("stamp-jump:at=2,by=0.5,topic=imu", kStart);
  EXPECT_FALSE(f(imuAt(kStart + 1.9)).affected);
  const Outcome o = f(imuAt(kStart + 2.1));
  EXPECT_NEAR(o.records[0].message.stamp(), kStart + 1.6, 1e-9);
  EXPECT_NEAR(o.records[0].record_time, kStart + 2.1, 1e-9);
  EXPECT_FALSE(f(scanAt(kStart + 2.1)).affected);
}

TEST(Faults, ScanFaults) {
  Fault drop = makeFault("drop-scans:every=5", kStart);
  int kept = 0;
  for (int i = 0; i < 20; ++i) kept += static_cast<int>(drop(scanAt(kStart + 0.1 * i)).records.size());
  EXPECT_EQ(kept, 16);

  Fault outage = makeFault("lidar-outage:at=1,length=3", kStart);
  EXPECT_TRUE(outage(scanAt(kStart + 3.9)).records.empty());
  EXPECT_EQ(outage(scanAt(kStart + 4.0)).records.size(), 1u);

  EXPECT_TRUE(scanIn(makeFault("empty-scan:at=1", kStart)(scanAt(kStart + 1.0))).points.empty());
  const Outcome nan = makeFault("nan-scan:at=1", kStart)(scanAt(kStart + 1.0));
  for (const auto& p : scanIn(nan).points)
    EXPECT_TRUE(std::isnan(p.x) && std::isnan(p.y) && std::isnan(p.z));
  EXPECT_EQ(scanIn(makeFault("occlude:at=1,keep=0.25", kStart)(scanAt(kStart + 1.0, 40))).points.size(), 10u);

  const Outcome future = makeFault("future-scan:at=1,by=5", kStart)(scanAt(kStart + 1.0));
  EXPECT_NEAR(future.records[0].message.stamp(), kStart + 6.0, 1e-9);
  EXPECT_NEAR(future.records[0].record_time, kStart + 1.0, 1e-9);

  const Outcome offset = makeFault("lidar-offset:by=0.02", kStart)(scanAt(kStart + 1.0));
  EXPECT_NEAR(offset.records[0].message.stamp(), kStart + 1.02, 1e-9);
}

TEST(Faults, GpsFaults) {
  const GpsFix jumped = fixIn(makeFault("gps-jump:at=1,by=50", kStart)(fixAt(kStart + 1.0)));
  const double east = (jumped.value.y() - 9.0) * M_PI / 180.0 * 6378137.0 * std::cos(M_PI / 4);
  EXPECT_NEAR(east, 50.0, 1e-6);
  EXPECT_EQ(fixIn(makeFault("gps-nofix:at=1", kStart)(fixAt(kStart + 1.0))).status, GpsFix::Status::NoFix);
  EXPECT_TRUE(fixIn(makeFault("gps-zero-cov", kStart)(fixAt(kStart + 50.0))).covariance.isZero());
  EXPECT_DOUBLE_EQ(fixIn(makeFault("gps-altitude:by=30", kStart)(fixAt(kStart))).value.z(), 130.0);
}

// A bag whose IMU burst is recorded reversed reaches the reader out of order, which counts it
// and restores the stamp order.
TEST(InjectFault, ReversedBurstIsSeenAndReorderedByTheReader) {
  const auto dir = std::filesystem::temp_directory_path() / "liosam_fault_test";
  std::filesystem::create_directories(dir);
  const std::string in = (dir / "in.bag").string(), out = (dir / "out.bag").string();
  {
    io::BagWriter w(in);
    for (int i = 0; i < 400; ++i) w.writeImu("imu_raw", std::get<ImuSample>(imuAt(kStart + 0.005 * i).message.data));
    for (int i = 0; i < 20; ++i) w.writeCloud("points_raw", std::get<LidarScan>(scanAt(kStart + 0.1 * i).message.data), io::CloudLayout::XYZI);
  }
  const RewriteCounts counts = injectFault(in, out, "imu-reverse:at=0.5,length=0.1");
  EXPECT_EQ(counts.read, 420u);
  EXPECT_EQ(counts.written, 420u);
  EXPECT_EQ(counts.affected, 20u);

  io::BagReader reader(out);
  reader.selectTopics({"imu_raw", "points_raw"});
  double last = 0.0;
  std::size_t n = 0;
  while (auto m = reader.next()) {
    EXPECT_GE(m->stamp(), last);
    last = m->stamp();
    ++n;
  }
  EXPECT_EQ(n, 420u);
  EXPECT_EQ(reader.stats().backwards_stamps, 19u);
  EXPECT_EQ(reader.stats().late, 0u);
}

}  // namespace
}  // namespace liosam::faults
