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
                               const std::vector<Pose>& poses,
                               frontend::PointCloud odometry::Keyframe::*cloud, double leaf,
                               const Pose& T_imu_lidar) {
  registration::PointCloud world;
  for (std::size_t i = 0; i < keyframes.size() && i < poses.size(); ++i) {
    const registration::PointCloud part =
        registration::transformCloud(keyframes[i].*cloud, poses[i] * T_imu_lidar);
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
      online_(dir_ + "/trajectory_online.tum", TrajectoryFormat::Tum) {
  tum_.emplace(dir_ + "/trajectory.tum", TrajectoryFormat::Tum);
  kitti_.emplace(dir_ + "/trajectory_kitti.txt", TrajectoryFormat::Kitti);
  lidar_tum_.emplace(dir_ + "/trajectory_lidar.tum", TrajectoryFormat::Tum);
}

void RunOutputs::writeScan(const odometry::ScanResult& result) {
  const StampedPose body{result.stamp, result.T_world_imu_at_stamp};
  online_.write(body);
  if (!tum_) return;  // the corrected trajectory is final
  tum_->write(body);
  kitti_->write(body);
  lidar_tum_->write({result.stamp, result.T_world_imu_at_stamp * T_imu_lidar_});
}

void RunOutputs::writeCorrectedTrajectory(const Trajectory& corrected) {
  tum_.reset();
  kitti_.reset();
  lidar_tum_.reset();
  Trajectory lidar = corrected;
  for (auto& s : lidar) s.pose = s.pose * T_imu_lidar_;
  writeTrajectory(dir_ + "/trajectory.tum", corrected, TrajectoryFormat::Tum);
  writeTrajectory(dir_ + "/trajectory_kitti.txt", corrected, TrajectoryFormat::Kitti);
  writeTrajectory(dir_ + "/trajectory_lidar.tum", lidar, TrajectoryFormat::Tum);
}

void RunOutputs::writeMaps(const std::vector<odometry::Keyframe>& keyframes,
                           const std::vector<Pose>& poses, const PoseGraphExport& graph,
                           double map_leaf) {
  Trajectory stamped;
  for (std::size_t i = 0; i < keyframes.size() && i < poses.size(); ++i)
    stamped.push_back({keyframes[i].t, poses[i]});
  writeTrajectory(dir_ + "/keyframes.tum", stamped, TrajectoryFormat::Tum);
  writeG2o(dir_ + "/graph.g2o", graph);
  using K = odometry::Keyframe;
  writePcd(dir_ + "/map_edges.pcd", worldMap(keyframes, poses, &K::edges, map_leaf, T_imu_lidar_));
  writePcd(dir_ + "/map_planes.pcd", worldMap(keyframes, poses, &K::planes, map_leaf, T_imu_lidar_));
  writePcd(dir_ + "/map_cloud.pcd", worldMap(keyframes, poses, &K::cloud, map_leaf, T_imu_lidar_));
}

void RunOutputs::writeSummary(const nlohmann::json& summary) {
  writeJson(dir_ + "/summary.json", summary);
}

}  // namespace liosam::pipeline
