// Lidar faults on the 25 s simulated campus walk, end to end (see robustness_imu_test.cpp for
// what every case checks; fault-free: ATE 0.036 m, end-to-end 0.18 m).
#include <gtest/gtest.h>

#include "robustness_fixture.hpp"

namespace liosam::faults::test {
namespace {

void expectFinishedAndFinite(const CaseResult& r) {
  EXPECT_FALSE(r.summary["interrupted"].get<bool>());
  EXPECT_EQ(nonFiniteOutput(r.out_dir), "");
}

TEST(LidarFaults, OneScanInFiveDropped) {
  const CaseResult r = runFault("drop_scans", "drop-scans:every=5");
  expectFinishedAndFinite(r);
  EXPECT_EQ(r.summary["input"]["cloud_messages"], 200);  // of 250
  EXPECT_LT(r.error.ate_translation.rmse, 0.10);  // measured 0.045 m
  EXPECT_LT(r.error.end_to_end, 0.45);            // measured 0.21 m
}

TEST(LidarFaults, ThreeSecondOutageIsBridgedByTheImu) {
  const CaseResult r = runFault("lidar_outage", "lidar-outage:at=10,length=3");
  expectFinishedAndFinite(r);
  EXPECT_EQ(r.summary["input"]["cloud_messages"], 220);
  EXPECT_EQ(r.summary["odometry"]["reinitializations"], 0);
  EXPECT_LT(r.error.ate_translation.rmse, 0.08);  // measured 0.035 m
  EXPECT_LT(r.error.end_to_end, 0.4);             // measured 0.18 m
}

TEST(LidarFaults, EmptyScanFallsBackToTheImu) {
  const CaseResult r = runFault("empty_scan", "empty-scan:at=10");
  expectFinishedAndFinite(r);
  EXPECT_EQ(r.summary["odometry"]["imu_only"], 1);
  EXPECT_LT(r.error.ate_translation.rmse, 0.08);  // measured 0.038 m
  EXPECT_LT(r.error.end_to_end, 0.4);
}

TEST(LidarFaults, AllNanScanIsDroppedPointByPointAndFallsBackToTheImu) {
  const CaseResult r = runFault("nan_scan", "nan-scan:at=10");
  expectFinishedAndFinite(r);
  EXPECT_GT(r.summary["input"]["cloud_points_dropped"].get<int>(), 10000);  // one whole scan
  EXPECT_EQ(r.summary["odometry"]["imu_only"], 1);
  EXPECT_LT(r.error.ate_translation.rmse, 0.08);  // measured 0.038 m
  EXPECT_LT(r.error.end_to_end, 0.4);
}

TEST(LidarFaults, HalfASecondOfNinetyPercentOcclusion) {
  const CaseResult r = runFault("occlusion", "occlude:at=10,length=0.5,keep=0.1");
  expectFinishedAndFinite(r);
  // The 5 occluded scans have too few features to register (LIO-SAM's gate): each one, and
  // no other, is carried by the IMU.
  EXPECT_EQ(r.summary["odometry"]["imu_only"].get<int>(), 5);
  EXPECT_LT(r.error.ate_translation.rmse, 0.08);  // measured 0.037 m
  EXPECT_LT(r.error.end_to_end, 0.4);
}

TEST(LidarFaults, ScanStampedInTheFutureIsSkipped) {
  for (const char* by : {"5", "100000"}) {
    SCOPED_TRACE(by);
    const CaseResult r = runFault("future_scan", std::string("future-scan:at=10,by=") + by);
    expectFinishedAndFinite(r);
    EXPECT_EQ(r.summary["input"]["skipped_bad_messages"], 1);
    EXPECT_EQ(r.summary["input"]["cloud_messages"], 249);
    EXPECT_LT(r.error.ate_translation.rmse, 0.08);
    EXPECT_LT(r.error.end_to_end, 0.4);
  }
}

TEST(LidarFaults, TwentyMillisecondClockOffsetDegradesGracefully) {
  const CaseResult r = runFault("lidar_offset", "lidar-offset:by=0.02");
  expectFinishedAndFinite(r);
  EXPECT_EQ(r.summary["odometry"]["reinitializations"], 0);
  // Measured: ATE 0.059 m, end-to-end 0.36 m (1.6x / 2x the fault-free run): nothing
  // estimates the offset (neither does LIO-SAM), so this bounds the damage it does.
  EXPECT_LT(r.error.ate_translation.rmse, 0.12);
  EXPECT_LT(r.error.end_to_end, 0.7);
}

}  // namespace
}  // namespace liosam::faults::test
