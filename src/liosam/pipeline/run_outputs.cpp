#include "liosam/pipeline/run_outputs.hpp"

#include <filesystem>
#include <utility>

#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <tbb/parallel_invoke.h>

#include "liosam/output/g2o_file.hpp"
#include "liosam/output/json_file.hpp"
#include "liosam/output/keyframe_cloud_file.hpp"
#include "liosam/output/pcd_file.hpp"
#include "liosam/pipeline/world_map.hpp"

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
  WorldMap map(leaf);
  for (std::size_t i = 0; i < keyframes.size() && i < poses.size(); ++i)
    map.add(keyframes[i].*cloud, poses[i] * T_imu_lidar);
  return map.takePoints();
}

/// The full-cloud map from the clouds the run wrote to `path` (records of keyframes without
/// a pose are left out; a record cut short ends the map there, with a warning).
std::vector<MapPoint> cloudMap(const std::string& path, const std::vector<Pose>& poses,
                               double leaf, const Pose& T_imu_lidar) {
  WorldMap map(leaf);
  KeyframeCloudReader reader(path);
  KeyframeCloud record;
  while (reader.next(&record)) {
    if (record.id >= 0 && static_cast<std::size_t>(record.id) < poses.size())
      map.add(record.points, poses[static_cast<std::size_t>(record.id)] * T_imu_lidar);
  }
  if (reader.damaged())
    spdlog::warn("'{}' ends in a damaged record: map_cloud.pcd has the keyframes before it", path);
  return map.takePoints();
}

}  // namespace

RunOutputs::RunOutputs(const std::string& dir, const Pose& T_imu_lidar)
    : dir_(prepare(dir)), T_imu_lidar_(T_imu_lidar),
      online_(dir_ + "/trajectory_online.tum", TrajectoryFormat::Tum),
      clouds_(dir_ + "/keyframe_clouds.bin") {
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

void RunOutputs::writeKeyframeCloud(int id, double t, const frontend::PointCloud& cloud) {
  clouds_.append(id, t, cloud);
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
  const auto write = [&](const char* name, frontend::PointCloud K::*cloud) {
    writePcd(dir_ + name, worldMap(keyframes, poses, cloud, map_leaf, T_imu_lidar_));
  };
  // Three independent maps: the full cloud (most points, read back from the keyframe cloud
  // file) on one core, edges and planes on the other.
  tbb::parallel_invoke(
      [&] { writePcd(dir_ + "/map_cloud.pcd", cloudMap(clouds_.path(), poses, map_leaf, T_imu_lidar_)); },
      [&] {
        write("/map_edges.pcd", &K::edges);
        write("/map_planes.pcd", &K::planes);
      });
}

void RunOutputs::writeSummary(const nlohmann::json& summary) {
  writeJson(dir_ + "/summary.json", summary);
}

}  // namespace liosam::pipeline
