#include "liosam/graph/sim_keyframes.hpp"

#include "liosam/core/so3.hpp"
#include "liosam/frontend/front_end.hpp"
#include "liosam/registration/voxel_downsample.hpp"
#include "liosam/sim/lidar_simulator.hpp"
#include "liosam/sim/scenario.hpp"

namespace liosam::graph::test_sim {
namespace {

SimKeyframes build() {
  sim::ScenarioOptions options;
  options.name = "campus";
  options.scale = 0.1;
  options.seed = 3;
  const sim::Scenario sc = sim::makeScenario(options);
  const Config config;
  SimKeyframes out;
  out.T_imu_lidar = sc.T_imu_lidar;
  odometry::Matrix6d information = odometry::Matrix6d::Zero();  // a stand-in registration information
  information.diagonal() << Vec3::Constant(1e4), Vec3::Constant(1e6);
  const double period = sc.lidar.period();
  std::optional<Pose> last;
  for (std::uint64_t k = 0;; ++k) {
    const double t = sc.start_time + static_cast<double>(k) * period;
    if (t + period > sc.end_time) break;
    const Pose T_wl = sc.trajectory.pose(t + period) * sc.T_imu_lidar;
    if (last) {
      const Pose d = last->inverse() * T_wl;
      if (d.translation().norm() <= 1.0 && so3::log(Mat3(d.linear())).norm() <= 0.2) continue;
    }
    last = T_wl;
    sim::ScanOptions scan_options;
    scan_options.seed = 17;
    const LidarScan scan = sim::simulateScan(sc.world, sc.trajectory, sc.T_imu_lidar, sc.lidar, t, k, scan_options);
    Trajectory poses;
    for (double s = t - 0.01; s <= t + period + 0.01; s += 0.002) poses.push_back({s, sc.trajectory.pose(s)});
    const frontend::FrontEndResult fe = frontend::processScan(scan, poses, sc.T_imu_lidar, config, std::nullopt);
    odometry::Keyframe kf;
    kf.id = static_cast<int>(out.keyframes.size());
    kf.t = fe.scan_end_time;
    kf.T_world_imu = sc.trajectory.pose(fe.scan_end_time);
    kf.T_world_lidar = kf.T_world_imu * sc.T_imu_lidar;
    kf.edges = fe.features.edges;
    kf.planes = fe.features.planes;
    kf.cloud = registration::voxelDownsample(fe.features.cloud, config.output.map_leaf);
    kf.information = kf.id == 0 ? odometry::Matrix6d::Zero() : information;
    out.keyframes.push_back(std::move(kf));
  }
  return out;
}

}  // namespace

const SimKeyframes& campusLoop() {
  static const SimKeyframes keyframes = build();
  return keyframes;
}

}  // namespace liosam::graph::test_sim
