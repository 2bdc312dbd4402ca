#include "liosam/sim/trajectory_model.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "liosam/core/so3.hpp"
#include "liosam/sim/imu_simulator.hpp"
#include "liosam/sim/scenario.hpp"

namespace liosam::sim {
namespace {

ScenarioOptions shortOptions(const std::string& name, double duration) {
  ScenarioOptions o;
  o.name = name;
  o.duration = duration;
  o.noise_free = true;
  return o;
}

class ScenarioKinematics : public ::testing::TestWithParam<const char*> {};

TEST_P(ScenarioKinematics, DerivativesMatchFiniteDifferences) {
  const Scenario sc = makeScenario(shortOptions(GetParam(), 12.0));
  const TrajectoryModel& tr = sc.trajectory;
  for (double t = sc.start_time + 0.3; t < sc.end_time - 0.3; t += 0.173) {
    // Absolute times near 1.7e9 s: use the step the doubles really have.
    const double t0 = t - 1e-4, t1 = t + 1e-4, h2 = t1 - t0;
    const Kinematics k = tr.kinematics(0.5 * (t0 + t1));
    const Vec3 v_fd = (tr.position(t1) - tr.position(t0)) / h2;
    const Vec3 a_fd = (tr.velocity(t1) - tr.velocity(t0)) / h2;
    const Vec3 w_fd =
        so3::log(Quat(tr.pose(t0).linear().transpose() * tr.pose(t1).linear())) / h2;
    EXPECT_LT((k.velocity - v_fd).norm(), 1e-5) << GetParam() << " t=" << t - sc.start_time;
    EXPECT_LT((k.acceleration - a_fd).norm(), 2e-3) << GetParam() << " t=" << t - sc.start_time;
    EXPECT_LT((k.angular_velocity - w_fd).norm(), 1e-4) << GetParam() << " t=" << t - sc.start_time;
    EXPECT_NEAR(k.R_world_imu.determinant(), 1.0, 1e-12);
  }
}

// Integrating the noise-free IMU from the true initial state must track the ground truth.
TEST_P(ScenarioKinematics, IntegratedImuTracksGroundTruth) {
  ScenarioOptions o = shortOptions(GetParam(), 10.0);
  const Scenario sc = makeScenario(o);
  ImuSimulator imu(sc.trajectory, sc.imu, sc.start_time, 3);
  const double g = sc.imu.noise.gravity;
  const Vec3 gravity(0.0, 0.0, -g);
  const Kinematics k0 = sc.trajectory.kinematics(sc.start_time);
  Mat3 R = k0.R_world_imu;
  Vec3 v = k0.velocity, p = k0.position;
  ImuSample prev = imu.next();
  double max_err = 0.0, max_rot = 0.0;
  while (imu.nextTime() <= sc.end_time) {
    const ImuSample cur = imu.next();
    const double dt = cur.t - prev.t;
    // Midpoint rule: rotation with the mean rate, acceleration averaged at both ends.
    const Vec3 a0 = R * prev.acc + gravity;
    const Mat3 R1 = R * so3::exp(Vec3(0.5 * dt * (prev.gyro + cur.gyro))).toRotationMatrix();
    const Vec3 a1 = R1 * cur.acc + gravity;
    p += v * dt + dt * dt / 6.0 * (2.0 * a0 + a1);
    v += 0.5 * dt * (a0 + a1);
    R = R1;
    prev = cur;
    const Pose gt = sc.trajectory.pose(cur.t);
    max_err = std::max(max_err, (p - gt.translation()).norm());
    max_rot = std::max(max_rot, so3::log(Quat(gt.linear().transpose() * R)).norm());
  }
  EXPECT_LT(max_err, 0.03) << GetParam();
  EXPECT_LT(max_rot, 2e-3) << GetParam();
}

INSTANTIATE_TEST_SUITE_P(All, ScenarioKinematics,
                         ::testing::Values("rotation", "walking", "park", "drive"));

TEST(Scenario, StartsStandingStill) {
  const Scenario sc = makeScenario(shortOptions("drive", 5.0));
  const Vec3 p0 = sc.trajectory.position(sc.start_time);
  for (double t = sc.start_time; t < sc.start_time + 2.0; t += 0.05) {
    const Kinematics k = sc.trajectory.kinematics(t);
    EXPECT_LT(k.velocity.norm(), 1e-9);
    EXPECT_LT(k.angular_velocity.norm(), 1e-9);
    EXPECT_LT((k.position - p0).norm(), 1e-9);
    const ImuSample s = idealImu(sc.trajectory, t, 9.80511);
    EXPECT_NEAR(s.acc.norm(), 9.80511, 1e-6);
  }
  // And the car is moving a few seconds later.
  EXPECT_GT(sc.trajectory.velocity(sc.start_time + 4.5).norm(), 1.0);
}

TEST(Scenario, MovingStartSkipsTheStandstill) {
  ScenarioOptions o = shortOptions("walking", 5.0);
  o.moving_start = true;
  const Scenario sc = makeScenario(o);
  EXPECT_GT(sc.trajectory.velocity(sc.start_time).norm(), 0.5);
}

TEST(Scenario, ExtrinsicIsNonTrivial) {
  for (const std::string& name : scenarioNames()) {
    const Scenario sc = makeScenario(shortOptions(name, 3.0));
    const double angle = so3::log(Quat(sc.T_imu_lidar.linear())).norm();
    const double lever = sc.T_imu_lidar.translation().norm();
    EXPECT_GT(angle, 0.3) << name;
    EXPECT_GT(lever, 0.1) << name;
    EXPECT_LT(lever, 0.35) << name;
  }
}

TEST(Scenario, RotationScenarioIsAggressive) {
  const Scenario sc = makeScenario(shortOptions("rotation", 0.0));
  double max_rate = 0.0, max_move = 0.0;
  const Vec3 p0 = sc.trajectory.position(sc.start_time);
  for (double t = sc.start_time; t < sc.end_time; t += 0.01) {
    max_rate = std::max(max_rate, sc.trajectory.angularVelocity(t).norm());
    max_move = std::max(max_move, (sc.trajectory.position(t) - p0).norm());
  }
  EXPECT_GT(max_rate, 150.0 * 3.14159 / 180.0);
  EXPECT_LT(max_rate, 260.0 * 3.14159 / 180.0);
  EXPECT_LT(max_move, 0.5);
}

TEST(Scenario, LoopScenariosReturnToTheStart) {
  for (const char* name : {"campus", "park", "drive"}) {
    const Scenario sc = makeScenario(shortOptions(name, 0.0));
    const Vec3 a = sc.trajectory.position(sc.start_time), b = sc.trajectory.position(sc.end_time);
    EXPECT_LT((a - b).head<2>().norm(), 0.5) << name;
    EXPECT_GT(sc.path_length, 1000.0) << name;
  }
}

TEST(Scenario, ScaledLoopsStillReturnToTheStart) {
  for (const char* name : {"campus", "park", "drive"}) {
    ScenarioOptions full = shortOptions(name, 0.0), small = full;
    small.scale = 0.1;
    const Scenario a = makeScenario(full), b = makeScenario(small);
    const Vec3 p0 = b.trajectory.position(b.start_time), p1 = b.trajectory.position(b.end_time);
    EXPECT_LT((p0 - p1).head<2>().norm(), 0.5) << name;
    EXPECT_LT(b.path_length, 0.11 * a.path_length) << name;
    EXPECT_GT(b.path_length, 0.07 * a.path_length) << name;
  }
  ScenarioOptions bad = shortOptions("walking", 0.0);
  bad.scale = 0.0;
  EXPECT_THROW(makeScenario(bad), std::invalid_argument);
}

TEST(Scenario, UnknownNameThrows) {
  ScenarioOptions o;
  o.name = "moon";
  EXPECT_THROW(makeScenario(o), std::invalid_argument);
}

}  // namespace
}  // namespace liosam::sim
