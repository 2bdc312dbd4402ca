// Front end on simulated scans (liosam_sim): de-skew of a fast-turning, moving scan with the
// true and the IMU-propagated motion (liosam_imu), ring/time inference for clouds without
// those fields, and feature quality on that scan (sim_feature_truth.hpp; more scans in
// feature_quality_sim_test.cpp).
#include <algorithm>
#include <iostream>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "liosam/frontend/front_end.hpp"
#include "liosam/frontend/ring_time_inference.hpp"
#include "liosam/frontend/sim_feature_truth.hpp"
#include "liosam/imu/imu_buffer.hpp"
#include "liosam/imu/propagation.hpp"
#include "liosam/sim/imu_simulator.hpp"
#include "liosam/sim/lidar_simulator.hpp"
#include "liosam/sim/scenario.hpp"

namespace liosam::frontend {
namespace {

constexpr double kDeg = M_PI / 180.0;

/// value + rate * t in local time, as a quintic B-spline (which reproduces straight lines).
sim::Signal line(double value, double rate) {
  constexpr double t0 = -2.0, dt = 0.5;
  std::vector<double> control;
  for (int i = 0; i < 12; ++i) control.push_back(value + rate * (t0 + (i - 2) * dt));
  sim::Signal s;
  s.spline = sim::QuinticBSpline(t0, dt, control);
  return s;
}

/// The "rotation" scenario's dense world (buildings, walls, poles, trees, cars), crossed at
/// 2.1 m/s while yawing at 150 deg/s and rocking +-3 deg in pitch and roll.
struct FastTurn {
  sim::Scenario scenario;
  sim::TrajectoryModel trajectory;
  double stamp = 0.0;
  LidarScan scan;

  FastTurn() {
    sim::ScenarioOptions options;
    options.name = "rotation";
    options.duration = 4.0;
    options.seed = 3;
    scenario = sim::makeScenario(options);
    stamp = scenario.start_time + 1.0;
    const Vec3 p0 = scenario.trajectory.position(stamp);
    std::array<sim::Signal, 6> signals = {line(p0.x(), 2.0), line(p0.y(), 0.5), line(p0.z(), 0.0),
                                          line(0.3, 150.0 * kDeg), line(0.0, 0.0), line(0.0, 0.0)};
    signals[4].waves.push_back({3.0 * kDeg, 1.0, 0.0});
    signals[5].waves.push_back({3.0 * kDeg, 1.3, 1.0});
    trajectory = sim::TrajectoryModel(stamp, stamp - 2.0, stamp + 2.0, signals,
                                      scenario.trajectory.R_platform_imu());
    scan = sim::simulateScan(scenario.world, trajectory, scenario.T_imu_lidar, scenario.lidar,
                             stamp, 0);
  }

  Pose lidarPose(double t) const { return trajectory.pose(t) * scenario.T_imu_lidar; }

  Trajectory truePoses() const {
    Trajectory poses;
    for (double t = stamp - 0.01; t <= stamp + 0.11; t += 0.001) poses.push_back({t, trajectory.pose(t)});
    return poses;
  }

  /// T_world_imu from integrating the simulated (noisy, biased) IMU from the true state at
  /// the scan start, with the true initial bias.
  Trajectory imuPoses(double t_first, double t_last) const {
    const sim::ImuParams& params = scenario.imu;
    sim::ImuSimulator simulator(trajectory, params, stamp - 0.05, 7);
    imu::ImuBuffer buffer;
    while (simulator.nextTime() < t_last + 0.03) buffer.push(simulator.next());
    const sim::Kinematics k = trajectory.kinematics(t_first);
    imu::NavState state;
    state.t = t_first;
    state.q = Quat(k.R_world_imu);
    state.p = k.position;
    state.v = k.velocity;
    state.bias.acc = params.acc_bias;
    state.bias.gyr = params.gyro_bias;
    return imu::posesBetween(state, buffer, t_first, t_last,
                             imu::gravityVector(params.noise.gravity));
  }
};

const FastTurn& fastTurn() {
  static const FastTurn f;
  return f;
}

double medianDistance(const sim::World& world, const PointCloud& cloud, const Pose& T_world_lidar) {
  std::vector<double> d;
  for (const auto& p : cloud) d.push_back(world.distanceToSurface(T_world_lidar * p.cast<double>()));
  std::nth_element(d.begin(), d.begin() + d.size() / 2, d.end());
  return d[d.size() / 2];
}

TEST(FrontEndSim, FastTurningScanIsTurningFastAndMoving) {
  const FastTurn& f = fastTurn();
  const sim::Kinematics k = f.trajectory.kinematics(f.stamp + 0.05);
  EXPECT_GE(k.angular_velocity.norm(), 100.0 * kDeg);
  EXPECT_GE(k.velocity.norm(), 2.0);
  EXPECT_GT(f.scan.points.size(), 15000u);
}

TEST(FrontEndSim, DeskewWithTrueAndImuMotionAgreesWithTheWorld) {
  const FastTurn& f = fastTurn();
  const double noise = f.scenario.lidar.range_noise;
  const Config config;
  const FrontEndResult skewed =
      processScan(f.scan, {}, f.scenario.T_imu_lidar, config, std::nullopt);
  const FrontEndResult truth =
      processScan(f.scan, f.truePoses(), f.scenario.T_imu_lidar, config, std::nullopt);
  const FrontEndResult imu =
      processScan(f.scan, f.imuPoses(truth.scan_start_time, truth.scan_end_time),
                  f.scenario.T_imu_lidar, config, std::nullopt);
  ASSERT_EQ(truth.stats.deskew, DeskewSource::ImuTrajectory);
  ASSERT_EQ(imu.stats.deskew, DeskewSource::ImuTrajectory);
  const Pose T_end = f.lidarPose(truth.scan_end_time);
  const double d_skewed = medianDistance(f.scenario.world, skewed.features.cloud, T_end);
  const double d_truth = medianDistance(f.scenario.world, truth.features.cloud, T_end);
  const double d_imu = medianDistance(f.scenario.world, imu.features.cloud, T_end);
  std::cout << "median point-to-surface: skewed " << d_skewed << " m, true motion " << d_truth
            << " m, IMU motion " << d_imu << " m (range noise " << noise << " m)\n";
  EXPECT_GT(d_skewed, 3.0 * noise);
  EXPECT_LE(d_truth, 2.0 * noise);
  EXPECT_LE(d_imu, 3.0 * noise);
}

TEST(FrontEndSim, EdgesOnSimulatedEdgesAndPlanesOnPlanes) {
  const FastTurn& f = fastTurn();
  const Config config;
  const FrontEndResult r =
      processScan(f.scan, f.truePoses(), f.scenario.T_imu_lidar, config, std::nullopt);
  const test::FeatureQuality q =
      test::featureQuality(f.scenario.world, f.scenario.lidar.range_noise,
                           f.lidarPose(r.scan_end_time), f.scan, r, config);
  test::report("fast turn", q);
  EXPECT_GE(q.edges, 50u);
  EXPECT_GE(q.planes, 500u);
  EXPECT_GE(q.edgeShare(), 0.9);
  EXPECT_GE(q.planeShare(), 0.9);
}

/// Share of points whose inferred ring equals the truth and time is within 0.1 ms (two
/// VLP-16 firing cycles).
double ringTimeAgreement(const LidarScan& truth, bool shuffle) {
  std::vector<std::size_t> order(truth.points.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  if (shuffle) {
    std::mt19937 rng(17);
    std::shuffle(order.begin(), order.end(), rng);
  }
  std::vector<LidarPoint> points;
  for (std::size_t i : order) {
    LidarPoint p = truth.points[i];
    p.ring = -1;
    p.time = 0.f;
    points.push_back(p);
  }
  int n_scan = 0;
  for (const auto& p : truth.points) n_scan = std::max(n_scan, p.ring + 1);
  LidarConfig lidar;
  lidar.n_scan = n_scan;
  inferRings(points, lidar);
  const TimeInference info = inferTimesFromAzimuth(points, lidar);
  EXPECT_EQ(info.firing_order, !shuffle);
  std::size_t ok = 0;
  for (std::size_t k = 0; k < order.size(); ++k) {
    const LidarPoint& t = truth.points[order[k]];
    ok += points[k].ring == t.ring && std::abs(points[k].time - t.time) <= 1e-4f;
  }
  return static_cast<double>(ok) / order.size();
}

TEST(FrontEndSim, RingAndTimeOfStrippedCloudsMatchTheTruth) {
  for (int beams : {16, 64}) {
    sim::ScenarioOptions options;
    options.name = "walking";
    options.duration = 6.0;
    options.lidar_beams = beams;
    const sim::Scenario sc = sim::makeScenario(options);
    const LidarScan scan = sim::simulateScan(sc.world, sc.trajectory, sc.T_imu_lidar, sc.lidar,
                                             sc.start_time + 4.0, 1);
    ASSERT_EQ(sc.lidar.rings(), beams);
    for (bool shuffle : {false, true}) {
      const double agreement = ringTimeAgreement(scan, shuffle);
      std::cout << beams << " beams" << (shuffle ? ", shuffled" : ", firing order") << ": "
                << 100 * agreement << " % ring and time right\n";
      EXPECT_GE(agreement, 0.99) << beams << " beams, shuffled " << shuffle;
    }
  }
}

}  // namespace
}  // namespace liosam::frontend
