#include "liosam/pipeline/run_outputs.hpp"

#include <filesystem>

#include <fmt/format.h>

#include "liosam/output/g2o_file.hpp"
#include "liosam/output/json_file.hpp"
#include "liosam/output/pcd_file.hpp"
#include "liosam/registration/voxel_downsample.hpp"

namespace liosam::pipeline {
namespace {

std::string prepare(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir))
    throw std::runtime_error(fmt::format("cannot create output folder '{}': {}", dir, ec.message()));
  return dir;
}

std::vector<MapPoint> worldMap(const std::vector<odometry::Keyframe>& keyframes,
                               frontend::PointCloud odometry::Keyframe::*cloud, double leaf) {
  registration::PointCloud world;
  for (const auto& kf : keyframes) {
    const registration::PointCloud part = registration::transformCloud(kf.*cloud, kf.T_world_lidar);
    world.insert(world.end(), part.begin(), part.end());
  }
  const registration::PointCloud down = registration::voxelDownsample(world, leaf);
  std::vector<MapPoint> points;
  points.reserve(down.size());
  for (const auto& p : down) points.push_back({p.x(), p.y(), p.z(), 0.f});
  return points;
}

}  // namespace

RunOutputs::RunOutputs(const std::string& dir, const Pose& T_imu_lidar)
    : dir_(prepare(dir)), T_imu_lidar_(T_imu_lidar),
      tum_(dir_ + "/trajectory.tum", TrajectoryFormat::Tum),
      kitti_(dir_ + "/trajectory_kitti.txt", TrajectoryFormat::Kitti),
      lidar_tum_(dir_ + "/trajectory_lidar.tum", TrajectoryFormat::Tum) {}

void RunOutputs::writeScan(const odometry::ScanResult& result) {
  const StampedPose body{result.stamp, result.T_world_imu_at_stamp};
  tum_.write(body);
  kitti_.write(body);
  lidar_tum_.write({result.stamp, result.T_world_imu_at_stamp * T_imu_lidar_});
}

void RunOutputs::writeMaps(const std::vector<odometry::Keyframe>& keyframes, double map_leaf) {
  Trajectory poses;
  PoseGraphExport graph;
  for (std::size_t i = 0; i < keyframes.size(); ++i) {
    poses.push_back({keyframes[i].t, keyframes[i].T_world_imu});
    graph.vertices.push_back(keyframes[i].T_world_imu);
    if (i > 0) {
      GraphEdge e;
      e.from = static_cast<int>(i - 1);
      e.to = static_cast<int>(i);
      e.relative = keyframes[i - 1].T_world_imu.inverse() * keyframes[i].T_world_imu;
      e.information = keyframes[i].information;
      graph.edges.push_back(e);
    }
  }
  writeTrajectory(dir_ + "/keyframes.tum", poses, TrajectoryFormat::Tum);
  writeG2o(dir_ + "/graph.g2o", graph);
  writePcd(dir_ + "/map_edges.pcd", worldMap(keyframes, &odometry::Keyframe::edges, map_leaf));
  writePcd(dir_ + "/map_planes.pcd", worldMap(keyframes, &odometry::Keyframe::planes, map_leaf));
  writePcd(dir_ + "/map_cloud.pcd", worldMap(keyframes, &odometry::Keyframe::cloud, map_leaf));
}

void RunOutputs::writeSummary(const nlohmann::json& summary) {
  writeJson(dir_ + "/summary.json", summary);
}

}  // namespace liosam::pipeline
