#include "liosam/pipeline/run_outputs.hpp"

#include <cstdint>
#include <filesystem>
#include <utility>

#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <tbb/parallel_invoke.h>

#include "liosam/output/g2o_file.hpp"
#include "liosam/output/json_file.hpp"
#include "liosam/output/keyframe_cloud_file.hpp"
#include "liosam/output/pcd_file.hpp"
#include "liosam/registration/point_cloud.hpp"
#include "liosam/registration/voxel_hash_table.hpp"

namespace liosam::pipeline {
namespace {

std::string prepare(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir))
    throw std::runtime_error(fmt::format("cannot create output folder '{}': {}", dir, ec.message()));
  return dir;
}

/// One map from keyframe clouds, transformed and added keyframe by keyframe, so that only the
/// voxels and one transformed keyframe are held, never all the keyframes' points at once: the
/// points of registration::voxelDownsample(concatenation of the transformed clouds, leaf), bit
/// for bit (voxels in order of first appearance, each the mean of its points summed in double
/// in input order); `leaf` <= 0 keeps every point. (The transform is transformCloud's: the same
/// expression written out in the loop below gave 1-ulp differences on some drive points.)
class WorldMap {
 public:
  explicit WorldMap(double leaf) : leaf_(leaf), inverse_leaf_(1.0 / leaf) {}

  void add(const registration::PointCloud& cloud_lidar, const Pose& T_world_lidar) {
    for (const Eigen::Vector3f& p : registration::transformCloud(cloud_lidar, T_world_lidar)) {
      if (leaf_ <= 0.0) {
        kept_.push_back({p.x(), p.y(), p.z(), 0.f});
        continue;
      }
      const Eigen::Vector3d q = p.cast<double>();
      const auto next = static_cast<std::int32_t>(sums_.size());
      const auto voxel = static_cast<std::size_t>(
          index_of_.emplace(registration::voxelKeyOf(q.x(), q.y(), q.z(), inverse_leaf_), next));
      if (voxel == sums_.size()) {
        sums_.push_back(Eigen::Vector3d::Zero());
        counts_.push_back(0);
      }
      sums_[voxel] += q;
      ++counts_[voxel];
    }
  }

  /// The map's points; the map is left empty.
  std::vector<MapPoint> takePoints() {
    if (leaf_ <= 0.0) return std::move(kept_);
    std::vector<MapPoint> points;
    points.reserve(sums_.size());
    for (std::size_t v = 0; v < sums_.size(); ++v) {
      const Eigen::Vector3f p = (sums_[v] / static_cast<double>(counts_[v])).cast<float>();
      points.push_back({p.x(), p.y(), p.z(), 0.f});
    }
    return points;
  }

 private:
  double leaf_, inverse_leaf_;
  registration::VoxelHashTable index_of_;
  std::vector<Eigen::Vector3d> sums_;
  std::vector<std::uint32_t> counts_;
  std::vector<MapPoint> kept_;
};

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
