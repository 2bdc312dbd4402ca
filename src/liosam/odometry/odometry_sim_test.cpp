// LidarInertialOdometry on short simulated recordings (sim_run.hpp), against the truth.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "liosam/odometry/sim_run.hpp"

namespace liosam::odometry {
namespace {

// The drive starts still, then accelerates at ~2 m/s^2 on an open road whose first scans
// match mostly ground: the first seconds of motion are registered against a map of one
// scan. Plane matches to single lidar rings made the pose slide along the road by 0.5 m
// there and the estimator diverge (drift ~5 % over 40 s; 10 m off the truth after these
// 7 s). Measured since: at most 0.084 m. Cost: ~4 s.
TEST(OdometrySim, DriveStartOfMotionStaysOnTheTruth) {
  sim::ScenarioOptions options;
  options.name = "drive";
  options.duration = 7.0;
  const test::SimRun run = test::runScenario(options);
  ASSERT_GT(run.scans.size(), 55u);
  EXPECT_EQ(run.counters.reinitializations, 0u);
  EXPECT_GT(run.scans.back().true_velocity.norm(), 5.0);  // the test covers real motion
  EXPECT_LT(run.maxPositionError(), 0.2);
}

// A 4 s lidar outage at about 13 m/s: the first scan after it is 52 m from the newest
// keyframe, beyond the local map. It used to find no correspondence and, since only
// registered scans made keyframes, so did every later scan: the rest of the drive ran on the
// IMU alone (end-to-end 5.8 m after 30 s). Now that scan restarts the map at the IMU's pose
// and the next scans register. Cost: ~15 s.
TEST(OdometrySim, LidarOutageAtSpeedRestartsTheMapAndRegistersAgain) {
  sim::ScenarioOptions options;
  options.name = "drive";
  options.duration = 20.0;
  const test::SimRun run =
      test::runScenario(options, [](double t) { return t >= 10.0 && t < 14.0; });
  ASSERT_GT(run.scans.size(), 140u);  // 20 s less the outage and the IMU's first second
  // The truth moved more than 40 m during the outage.
  const double t0 = run.scenario.start_time;
  Vec3 before = Vec3::Zero(), after = Vec3::Zero();
  for (const test::SimRunScan& s : run.scans) {
    if (s.result.state.t - t0 < 10.0) before = s.truth.translation();
    if (after.isZero() && s.result.state.t - t0 > 14.0) after = s.truth.translation();
  }
  EXPECT_GT((after - before).norm(), 40.0);
  EXPECT_EQ(run.counters.map_reseeds, 1u);
  EXPECT_LE(run.counters.imu_only, 2u);
  EXPECT_EQ(run.counters.reinitializations, 0u);
  EXPECT_LT(run.maxPositionError(), 1.0);  // measured 0.41 m
}

// Biases after 30 s of a handheld walk (start still, then sharp turns), against the
// simulator's own bias random walks: the targets, gyro within 0.002 rad/s and
// accelerometer within 0.05 m/s^2. The accelerometer bias across gravity is indistinguishable
// from tilt while still; with gravity's tilt fixed the estimator cannot separate them once
// turns make them observable, and its error stays near the simulator's initial bias across
// gravity (0.064 m/s^2; measured 0.052 after 30 s), hence the run with estimateGravityTilt.
// Measured: gyro 0.00027-0.00029 rad/s, accelerometer 0.0038-0.0061 m/s^2 in total and
// 0.0002-0.0004 along gravity at the still start. Cost: ~10 s.
TEST(OdometrySim, WalkBiasesAfter30Seconds) {
  sim::ScenarioOptions options;
  options.name = "walking";
  options.duration = 32.0;
  const test::SimRun run =
      test::runScenario(options, {}, [](Config& c) { c.mapping.estimate_gravity = true; });
  ASSERT_FALSE(run.scans.empty());
  const test::SimRunScan& first = run.scans.front();
  const Vec3 up_body = first.truth.linear().transpose() * Vec3::UnitZ();
  int checked = 0;
  for (const test::SimRunScan& s : run.scans) {
    if (s.result.state.t - first.result.state.t < 30.0) continue;
    const imu::ImuBias& b = s.result.state.bias;
    EXPECT_LT((b.gyr - s.true_bias.gyr).norm(), 0.002) << "t=" << s.result.state.t;
    EXPECT_LT((b.acc - s.true_bias.acc).norm(), 0.02) << "t=" << s.result.state.t;
    EXPECT_LT(std::abs((b.acc - s.true_bias.acc).dot(up_body)), 0.005) << "t=" << s.result.state.t;
    // The result carries the estimated gravity, along the true vertical as the estimated
    // attitude places it in the map: measured 0.2-0.5 mrad off, where the configured vector
    // is 6.4-6.6 mrad off (the start's tilt).
    const Vec3 up_map = s.result.state.q * (s.truth.linear().transpose() * Vec3::UnitZ());
    const double angle = std::acos(std::clamp(-s.result.gravity.normalized().dot(up_map), -1.0, 1.0));
    EXPECT_LT(angle, 0.002) << "t=" << s.result.state.t;
    ++checked;
  }
  EXPECT_GT(checked, 5);
}

}  // namespace
}  // namespace liosam::odometry
