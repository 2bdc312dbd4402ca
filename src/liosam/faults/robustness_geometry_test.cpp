// Hard geometry and motion for the lidar-inertial odometry, on scenarios simulated in memory
// (odometry/sim_run.hpp: the truth, biases included, at every scan): standing still for a
// minute, an open field with nothing but the ground, a featureless corridor, and a start
// while moving. Bounds are the measured values (in each test's comment) with about 2x margin.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "liosam/core/so3.hpp"
#include "liosam/odometry/sim_run.hpp"

namespace liosam::faults::test {
namespace {

using odometry::test::SimRun;
using odometry::test::SimRunScan;

/// Largest orientation error (deg) after aligning the first scan's pose with the truth.
double maxRotationErrorDeg(const SimRun& run) {
  const Pose align = run.scans.front().truth * run.scans.front().result.state.pose().inverse();
  double worst = 0.0;
  for (const SimRunScan& s : run.scans) {
    const Mat3 R = (align * s.result.state.pose()).linear().transpose() * s.truth.linear();
    worst = std::max(worst, so3::log(R).norm());
  }
  return worst * 180.0 / 3.141592653589793;
}

sim::ScenarioOptions campus(double duration) {
  sim::ScenarioOptions options;
  options.name = "campus";
  options.duration = duration;
  return options;
}

// Standing still among the campus buildings: nothing may drift, no bias may run away. The
// accelerometer bias across gravity is indistinguishable from tilt while still, so only its
// component along gravity is held to the truth; across it the estimate may stay near zero
// (true 0.064 m/s^2), but its size must stay bounded. Measured over the minute (every scan
// after the first 10 s): position error 0.039 m, rotation error 0.104 deg, speed <= 0.029
// m/s, gyro bias error <= 0.00073 rad/s, accelerometer bias error along gravity <= 0.0017
// m/s^2, one keyframe. Cost: ~17 s on two cores.
TEST(GeometryFaults, StandingStillNeitherDriftsNorBlowsUpTheBiases) {
  sim::ScenarioOptions options = campus(60.0);
  options.standstill = 61.0;  // the spline starts moving ~0.15 s before the motion does
  const SimRun run = odometry::test::runScenario(options);
  ASSERT_GT(run.scans.size(), 580u);
  EXPECT_LT(run.scans.back().true_velocity.norm(), 1e-9);  // the platform really stood still
  EXPECT_EQ(run.counters.reinitializations, 0u);
  EXPECT_EQ(run.counters.imu_only, 0u);
  EXPECT_EQ(run.counters.keyframes, 1u);
  EXPECT_LT(run.maxPositionError(), 0.08);
  EXPECT_LT(maxRotationErrorDeg(run), 0.25);
  const double t0 = run.scenario.start_time;
  for (const SimRunScan& s : run.scans) {
    if (s.result.state.t - t0 < 10.0) continue;  // the biases converge
    SCOPED_TRACE(s.result.state.t - t0);
    const imu::ImuBias& b = s.result.state.bias;
    const Vec3 up_body = s.truth.linear().transpose() * Vec3::UnitZ();
    EXPECT_LT(s.result.state.v.norm(), 0.04);
    EXPECT_LT((b.gyr - s.true_bias.gyr).norm(), 0.002);
    EXPECT_LT(std::abs((b.acc - s.true_bias.acc).dot(up_body)), 0.004);
    EXPECT_LT(b.acc.norm(), 2.0 * s.true_bias.acc.norm());
  }
}

// Nothing but the terrain (hills of 1 m over 150 m): the scans constrain height, roll and
// pitch; along the ground the IMU carries. The run must finish, count its degenerate scans
// and never restart or drop to the IMU alone. Measured over 20 s (24 m of walk): 188 of 189
// scans degenerate, 28 keyframes, max position error 0.087 m, rotation error 0.36 deg.
// Cost: ~9 s.
TEST(GeometryFaults, OpenFieldWithOnlyGroundIsCountedDegenerateAndCarriedByTheImu) {
  sim::ScenarioOptions options = campus(20.0);
  options.open_field = true;
  const SimRun run = odometry::test::runScenario(options);
  ASSERT_GT(run.scans.size(), 180u);
  EXPECT_GT(run.counters.degenerate, run.scans.size() * 9 / 10);
  EXPECT_EQ(run.counters.reinitializations, 0u);
  EXPECT_EQ(run.counters.imu_only, 0u);
  EXPECT_GT((run.scans.back().truth.translation() - run.scans.front().truth.translation()).norm(), 20.0);
  EXPECT_LT(run.maxPositionError(), 0.2);
  EXPECT_LT(maxRotationErrorDeg(run), 0.75);
}

// The recording starts 2 s into the walk, at 1.46 m/s: the IMU initializes from moving
// samples (motion-compensated specific force, no still interval) after its first second.
// Measured over 20 s: 11 scans waiting for the IMU, none unregistered or restarted, max
// position error 0.124 m, rotation error 0.126 deg. Cost: ~9 s.
TEST(GeometryFaults, StartingWhileMovingInitializesAndTracks) {
  sim::ScenarioOptions options = campus(20.0);
  options.moving_start = true;
  const SimRun run = odometry::test::runScenario(options);
  ASSERT_GT(run.scans.size(), 180u);
  EXPECT_GT(run.scans.front().true_velocity.norm(), 1.0);  // the test covers a moving start
  EXPECT_LE(run.counters.waiting_for_imu, 11u);
  EXPECT_EQ(run.counters.reinitializations, 0u);
  EXPECT_EQ(run.counters.imu_only, 0u);
  EXPECT_LT(run.maxPositionError(), 0.25);
  EXPECT_LT(maxRotationErrorDeg(run), 0.3);
}

// The corridor scenario at a quarter of its size: 10 m of campus, 37.5 m between two
// featureless walls, then out again (61 m in 48 s). Inside, no scan measures the translation
// along the corridor; the scans say so and the IMU carries that direction. The run must not
// restart, drop to the IMU alone or diverge. Measured: 477 of 478 scans degenerate, 179 with
// a translation direction left to the IMU, max position error 0.465 m: along the corridor's
// axis 0.04 m when it enters, 0.37 m when it leaves, no longer growing after; across it and
// in height 0.28 and 0.16 m at the end, growing slowly all along. Rotation error 0.375 deg.
// Cost: ~17 s.
TEST(GeometryFaults, DegenerateCorridorIsCountedAndCarriedByTheImu) {
  sim::ScenarioOptions options;
  options.name = "corridor";
  options.scale = 0.25;
  const SimRun run = odometry::test::runScenario(options);
  ASSERT_GT(run.scans.size(), 470u);
  EXPECT_GT(run.counters.degenerate, run.scans.size() * 9 / 10);
  EXPECT_GT(run.counters.unconstrained_translation, 90u);
  EXPECT_EQ(run.counters.reinitializations, 0u);
  EXPECT_EQ(run.counters.imu_only, 0u);
  EXPECT_LT(run.maxPositionError(), 0.93);
  EXPECT_LT(maxRotationErrorDeg(run), 0.75);
}

}  // namespace
}  // namespace liosam::faults::test
