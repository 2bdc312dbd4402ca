// IMU faults on the 25 s simulated campus walk, end to end through pipeline::runBag. Every case:
// the run finishes, the summary counts what was injected, no output holds NaN/Inf, and the
// trajectory error stays within a bound measured on this recording (fault-free: ATE 0.036 m,
// end-to-end 0.18 m) with about 2x margin.
#include <gtest/gtest.h>

#include "liosam/output/trajectory_file.hpp"
#include "robustness_fixture.hpp"

namespace liosam::faults::test {
namespace {

void expectFinishedAndFinite(const CaseResult& r) {
  EXPECT_FALSE(r.summary["interrupted"].get<bool>());
  EXPECT_GT(r.summary["scans"].get<int>(), 150);
  EXPECT_EQ(nonFiniteOutput(r.out_dir), "");
}

TEST(ImuFaults, ShortGapsAreCountedAndBridged) {
  for (const double length : {0.05, 0.3}) {
    SCOPED_TRACE(length);
    const CaseResult r = runFault("imu_gap", "imu-gap:at=8,length=" + std::to_string(length));
    expectFinishedAndFinite(r);
    EXPECT_EQ(r.summary["imu"]["gaps"], 1);
    EXPECT_NEAR(r.summary["imu"]["longest_gap_s"].get<double>(), length + 0.005, 0.006);
    // Measured: 0.05 s: ATE 0.036 m, end-to-end 0.18 m; 0.3 s: 0.036 m, 0.16 m.
    EXPECT_LT(r.error.ate_translation.rmse, 0.08);
    EXPECT_LT(r.error.end_to_end, 0.4);
  }
}

TEST(ImuFaults, OneSecondGapIsCountedAndBridged) {
  const CaseResult r = runFault("imu_gap_1s", "imu-gap:at=8,length=1");
  expectFinishedAndFinite(r);
  EXPECT_EQ(r.summary["imu"]["gaps"], 1);
  EXPECT_NEAR(r.summary["imu"]["longest_gap_s"].get<double>(), 1.005, 0.006);
  // The scans inside the gap are predicted at constant velocity: measured ATE 0.019 m,
  // end-to-end 0.067 m (interpolated IMU had given ATE 1.76 m, end-to-end 5.9 m).
  EXPECT_GE(r.summary["odometry"]["imu_gap_scans"].get<int>(), 9);
  EXPECT_LE(r.summary["odometry"]["imu_gap_scans"].get<int>(), 12);
  EXPECT_LT(r.error.ate_translation.rmse, 0.15);
  EXPECT_LT(r.error.end_to_end, 0.6);
}

TEST(ImuFaults, DuplicatedBurstIsRejectedAndCounted) {
  const CaseResult r = runFault("imu_duplicate", "imu-duplicate:at=8,length=0.2");
  expectFinishedAndFinite(r);
  EXPECT_GE(r.rewrite.affected, 39u);  // every sample of 0.2 s at 200 Hz once more
  EXPECT_EQ(r.summary["imu"]["duplicates"], r.rewrite.affected);
  EXPECT_LT(r.error.ate_translation.rmse, 0.08);  // measured 0.036 m (unchanged)
  EXPECT_LT(r.error.end_to_end, 0.4);
}

TEST(ImuFaults, ReversedBurstIsRestoredByTheReader) {
  const CaseResult r = runFault("imu_reverse", "imu-reverse:at=8,length=0.2");
  expectFinishedAndFinite(r);
  EXPECT_GE(r.summary["input"]["backwards_stamps"].get<std::size_t>(), r.rewrite.affected - 2);
  EXPECT_EQ(r.summary["imu"]["out_of_order"], 0);  // the reorder window sorted them
  EXPECT_LT(r.error.ate_translation.rmse, 0.08);  // measured 0.036 m (unchanged)
  EXPECT_LT(r.error.end_to_end, 0.4);
}

TEST(ImuFaults, SamplesArrivingTooLateAreDroppedAndCounted) {
  const CaseResult r = runFault("imu_delay", "imu-delay:at=8,length=0.2,delay=1.5");
  expectFinishedAndFinite(r);
  EXPECT_EQ(r.summary["input"]["skipped_bad_messages"].get<std::size_t>() +
                r.summary["imu"]["out_of_order"].get<std::size_t>(), r.rewrite.affected);
  EXPECT_EQ(r.summary["imu"]["gaps"], 1);  // what is left is a 0.2 s gap
  EXPECT_LT(r.error.ate_translation.rmse, 0.08);  // measured 0.041 m
  EXPECT_LT(r.error.end_to_end, 0.4);
}

// The host clock steps back 0.5 s for every sensor: the reader skips the repeated stretch, so
// the estimator sees a 0.5 s jump of the world and its stamps stay 0.5 s behind the truth's
// from then on; the error is judged against the ground truth stamped by the same clock.
TEST(ImuFaults, ClockSteppedBackIsSkippedUntilItCatchesUp) {
  const CaseResult r = runFault("stamp_jump", "stamp-jump:at=10,by=0.5,topic=all");
  expectFinishedAndFinite(r);
  EXPECT_GE(r.summary["input"]["backwards_stamps"].get<int>(), 2);  // IMU and lidar
  EXPECT_GT(r.summary["input"]["skipped_bad_messages"].get<int>(), 100);  // 0.5 s of both
  // The truth on the sensors' clock: stamps from the step on are 0.5 s earlier, and the
  // stretch stamped twice is kept once, the first time (as the reader does).
  Trajectory truth;
  const Trajectory gt = readTrajectory(campus().groundtruth);
  const double step = gt.front().t + 10.0;
  for (StampedPose p : gt) {
    if (p.t >= step) p.t -= 0.5;
    if (truth.empty() || p.t > truth.back().t) truth.push_back(p);
  }
  const eval::Result e = eval::evaluate(truth, readTrajectory(r.out_dir + "/trajectory.tum"));
  // Measured: ATE 0.105 m (max 0.63 m at the jump), end-to-end 0.20 m.
  EXPECT_LT(e.ate_translation.rmse, 0.2);
  EXPECT_LT(e.end_to_end, 0.4);
}

TEST(ImuFaults, SaturatedGyroIsUsedAsMeasured) {
  // The campus walk never turns at 300 deg/s (nor does any simulated scenario: the rotation
  // one peaks near 200 deg/s), so clip at 30 deg/s, which the walk's turns exceed.
  const CaseResult r = runFault("gyro_saturation", "gyro-saturation:limit=30");
  expectFinishedAndFinite(r);
  // Measured: ATE 0.041 m, end-to-end 0.19 m.
  EXPECT_LT(r.error.ate_translation.rmse, 0.08);
  EXPECT_LT(r.error.end_to_end, 0.4);
}

// The rotation scenario turns at up to ~200 deg/s: clipped at 100 deg/s (1437 samples in
// 17 s), the clipped samples are counted (1377: a run of 3 identical values is needed to
// tell) and the extrinsic check leaves them out (with them its disagreement rose from 0.015
// to 0.123; without, 0.038: a harder clip would have reported a wrong extrinsic). Measured: ATE 0.037 m, rotation 1.8 deg (max 4.3),
// end-to-end 0.10 m (fault-free 0.009 m, 0.52 deg, 0.031 m). Cost: ~4 s, and ~10 s to
// simulate the recording once.
TEST(ImuFaults, GyroClippedAt100DegPerSecondIsCountedAndBounded) {
  const CaseResult r = runFault("gyro_saturation_100", "gyro-saturation:limit=100", rotation());
  expectFinishedAndFinite(r);
  EXPECT_GT(r.rewrite.affected, 1300u);
  EXPECT_GT(r.summary["imu"]["saturated"].get<std::size_t>(), r.rewrite.affected * 9 / 10);
  EXPECT_EQ(r.summary["extrinsic_check"]["verdict"], "agrees");
  EXPECT_EQ(r.summary["odometry"]["reinitializations"], 0);
  EXPECT_LT(r.error.ate_translation.rmse, 0.08);
  EXPECT_LT(r.error.ate_rotation.rmse, 4.0);
  EXPECT_LT(r.error.end_to_end, 0.2);
}

}  // namespace
}  // namespace liosam::faults::test
