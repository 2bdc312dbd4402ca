// ms per VLP-16 scan for the front end: projection + de-skew + features, and the pieces.
// Scenes: the analytic test room (every ray returns: 28 800 points), sensor turning at
// 115 deg/s and moving at 2.5 m/s; and a simulated scan of the "walking" scenario
// (liosam_sim: buildings, poles, trees, sky).
#include <benchmark/benchmark.h>

#include "liosam/core/so3.hpp"
#include "liosam/frontend/feature_extraction.hpp"
#include "liosam/frontend/front_end.hpp"
#include "liosam/frontend/projection.hpp"
#include "liosam/frontend/test_scene.hpp"
#include "liosam/sim/lidar_simulator.hpp"
#include "liosam/sim/scenario.hpp"

namespace liosam::frontend {
namespace {

constexpr double kStamp = 100.0;

Pose imuPose(double t) {
  Pose T = Pose::Identity();
  const double dt = t - kStamp;
  T.linear() = so3::exp(Vec3(0.3, 0.0, 2.0 * dt)).toRotationMatrix();
  T.translation() = Vec3(-1.0, 0.5, 0.2) + Vec3(2.0, 1.5, 0.1) * dt;
  return T;
}

struct Fixture {
  LidarScan scan;
  Trajectory imu;
  Pose T_imu_lidar = Pose::Identity();
  Config config;
  Fixture() {
    T_imu_lidar.translation() = Vec3(0.2, 0.0, 0.15);
    scan = test::spinScan(test::Room{}, test::vlp16Layout(),
                          [&](double t) { return imuPose(t) * T_imu_lidar; }, kStamp);
    for (double t = kStamp - 0.01; t <= kStamp + 0.11; t += 0.005) imu.push_back({t, imuPose(t)});
  }
};

const Fixture& fixture() {
  static const Fixture f;
  return f;
}

void BM_ProcessScan(benchmark::State& state) {
  const Fixture& f = fixture();
  for (auto _ : state) {
    benchmark::DoNotOptimize(processScan(f.scan, f.imu, f.T_imu_lidar, f.config, std::nullopt));
  }
  state.counters["points"] = static_cast<double>(f.scan.points.size());
}
BENCHMARK(BM_ProcessScan)->Unit(benchmark::kMillisecond);

void BM_ProcessScanWithoutRingAndTime(benchmark::State& state) {
  const Fixture& f = fixture();
  LidarScan bare = f.scan;
  bare.has_ring = bare.has_time = false;
  for (auto _ : state) {
    benchmark::DoNotOptimize(processScan(bare, f.imu, f.T_imu_lidar, f.config, std::nullopt));
  }
}
BENCHMARK(BM_ProcessScanWithoutRingAndTime)->Unit(benchmark::kMillisecond);

void BM_ProcessScanSimulatedWalk(benchmark::State& state) {
  sim::ScenarioOptions options;
  options.name = "walking";
  options.duration = 12.0;
  const sim::Scenario sc = sim::makeScenario(options);
  const double stamp = sc.start_time + 10.0;
  const LidarScan scan =
      sim::simulateScan(sc.world, sc.trajectory, sc.T_imu_lidar, sc.lidar, stamp, 0);
  Trajectory imu;
  for (double t = stamp - 0.01; t <= stamp + 0.11; t += 0.005) imu.push_back({t, sc.trajectory.pose(t)});
  const Config config;
  for (auto _ : state) {
    benchmark::DoNotOptimize(processScan(scan, imu, sc.T_imu_lidar, config, std::nullopt));
  }
  state.counters["points"] = static_cast<double>(scan.points.size());
}
BENCHMARK(BM_ProcessScanSimulatedWalk)->Unit(benchmark::kMillisecond);

void BM_Projection(benchmark::State& state) {
  const Fixture& f = fixture();
  for (auto _ : state) {
    ProjectionCounts counts;
    benchmark::DoNotOptimize(projectToRangeImage(f.scan.points, f.config.lidar, &counts));
  }
}
BENCHMARK(BM_Projection)->Unit(benchmark::kMillisecond);

void BM_Deskew(benchmark::State& state) {
  const Fixture& f = fixture();
  ProjectionCounts counts;
  const ProjectedScan projected = projectToRangeImage(f.scan.points, f.config.lidar, &counts);
  for (auto _ : state) {
    const auto motion = motionFromTrajectory(f.imu, f.T_imu_lidar, kStamp, 0.0, 0.1, 0.005);
    benchmark::DoNotOptimize(deskewToScanEnd(*motion, projected.points));
  }
}
BENCHMARK(BM_Deskew)->Unit(benchmark::kMillisecond);

void BM_RingFeatures(benchmark::State& state) {
  const Fixture& f = fixture();
  ProjectionCounts counts;
  const ProjectedScan projected = projectToRangeImage(f.scan.points, f.config.lidar, &counts);
  PointCloud points;
  for (const auto& p : projected.points) points.push_back(p.xyz);
  for (auto _ : state) {
    benchmark::DoNotOptimize(extractRingFeatures(projected, points, f.config.features));
  }
}
BENCHMARK(BM_RingFeatures)->Unit(benchmark::kMillisecond);

// The main thread's share of the features (completeScan): gathering the chosen points of the
// de-skewed cloud and downsampling the plane candidates; on a simulated walking scan.
void BM_GatherRingFeaturesSimulatedWalk(benchmark::State& state) {
  sim::ScenarioOptions options;
  options.name = "walking";
  options.duration = 12.0;
  const sim::Scenario sc = sim::makeScenario(options);
  const LidarScan scan =
      sim::simulateScan(sc.world, sc.trajectory, sc.T_imu_lidar, sc.lidar, sc.start_time + 10.0, 0);
  const Config config;
  ProjectionCounts counts;
  const ProjectedScan projected = projectToRangeImage(scan.points, config.lidar, &counts);
  PointCloud points;
  for (const auto& p : projected.points) points.push_back(p.xyz);
  const RingFeatureChoice choice = chooseRingFeatures(projected, config.features);
  for (auto _ : state) benchmark::DoNotOptimize(gatherRingFeatures(choice, points, config.features));
  state.counters["plane_candidates"] = static_cast<double>(choice.plane_candidates.size());
}
BENCHMARK(BM_GatherRingFeaturesSimulatedWalk)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace liosam::frontend

BENCHMARK_MAIN();
