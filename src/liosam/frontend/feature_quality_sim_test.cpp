// Feature quality on simulated scans (liosam_sim), against the world's geometry: see
// sim_feature_truth.hpp for what makes an edge or planar feature right.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "liosam/frontend/front_end.hpp"
#include "liosam/frontend/sim_feature_truth.hpp"
#include "liosam/sim/lidar_simulator.hpp"
#include "liosam/sim/scenario.hpp"

namespace liosam::frontend {
namespace {

using test::FeatureQuality;
using test::report;

/// Scans along a scenario's path, de-skewed with the true motion.
FeatureQuality alongPath(const sim::ScenarioOptions& options, const std::vector<double>& times,
                         const Config& config) {
  const sim::Scenario sc = sim::makeScenario(options);
  FeatureQuality total;
  for (double dt : times) {
    const double stamp = sc.start_time + dt;
    const LidarScan scan = sim::simulateScan(sc.world, sc.trajectory, sc.T_imu_lidar, sc.lidar,
                                             stamp, static_cast<std::uint64_t>(dt));
    Trajectory poses;
    for (double t = stamp - 0.01; t <= stamp + 0.11; t += 0.005) {
      poses.push_back({t, sc.trajectory.pose(t)});
    }
    const FrontEndResult r = processScan(scan, poses, sc.T_imu_lidar, config, std::nullopt);
    const FeatureQuality q =
        test::featureQuality(sc.world, sc.lidar.range_noise,
                             sc.trajectory.pose(r.scan_end_time) * sc.T_imu_lidar, scan, r, config);
    report(options.name + " t+" + std::to_string(static_cast<int>(dt)), q);
    EXPECT_GE(q.edges, static_cast<std::size_t>(config.features.edge_min_valid));
    EXPECT_GE(q.planes, static_cast<std::size_t>(config.features.surf_min_valid));
    total.add(q);
  }
  return total;
}

TEST(FeatureQualitySim, EdgesOnEdgesAndPlanesOnPlanesAlongTheCampusAndWalkingPaths) {
  const Config config;
  FeatureQuality total;
  for (const char* name : {"campus", "walking"}) {
    sim::ScenarioOptions options;
    options.name = name;
    options.duration = 26.0;
    options.seed = 5;
    total.add(alongPath(options, {4.0, 11.0, 18.0, 25.0}, config));
  }
  report("all 8 scans", total);
  EXPECT_GE(total.edges, 400u);
  // The issue asks for 90 %. These 8 scans give 96.8 % (5 of 502 on faces); before edges had
  // to be smoothness peaks and occluded sides of sloping surfaces were marked, 92.9 % with
  // 24 of 552 on faces (building sides next to foliage, trunks, and sector boundaries):
  // the bounds below catch that regression.
  EXPECT_GE(total.edgeShare(), 0.95);
  EXPECT_LE(total.edgesOnFaces(), 0.02);
  EXPECT_GE(total.planeShare(), 0.95);
}

TEST(FeatureQualitySim, OusterLayoutRingMajorPoints) {
  // OS1-64: 1024 columns, all beams of a column at once, points stored ring by ring, 3 cm
  // range noise. On a flat surface the smoothness sum has standard deviation sqrt(110) *
  // sigma (0.31 m here, 0.21 m at VLP-16's 2 cm), so LIO-SAM's edgeThreshold 1.0 is passed
  // by 3.2-sigma noise: of 65 000 points a scan, ~100 candidates on faces and ground bumps
  // (these 2 scans: 81.5 % on edges). edgeThreshold 2.0 (4.5 sigma) is this sensor's setting.
  sim::ScenarioOptions options;
  options.name = "campus";
  options.duration = 12.0;
  options.seed = 5;
  options.lidar_beams = 64;
  options.ouster = true;
  Config config;
  config.lidar.type = LidarType::Ouster;
  config.lidar.n_scan = 64;
  config.lidar.horizon_scan = 1024;
  config.features.edge_threshold = 2.0;
  const FeatureQuality q = alongPath(options, {4.0, 11.0}, config);
  report("Ouster 64, 2 scans", q);
  EXPECT_GE(q.edgeShare(), 0.9);
  EXPECT_GE(q.planeShare(), 0.9);
}

}  // namespace
}  // namespace liosam::frontend
