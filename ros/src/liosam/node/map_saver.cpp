#include "liosam/node/map_saver.hpp"

#include <filesystem>
#include <stdexcept>

#include <fmt/format.h>

#include "liosam/node/map_clouds.hpp"
#include "liosam/output/pcd_file.hpp"
#include "liosam/output/trajectory_file.hpp"

namespace liosam::node {
namespace fs = std::filesystem;
namespace {

const char* const kStems[] = {"map_cloud", "map_edges", "map_planes", "keyframes"};
const char* const kExtensions[] = {".pcd", ".pcd", ".pcd", ".tum"};
constexpr int kFiles = 4;

bool taken(const fs::path& path) {
  std::error_code ec;
  const bool exists = fs::exists(fs::symlink_status(path, ec));
  const bool part = fs::exists(fs::symlink_status(path.string() + ".part", ec));
  return exists || part;
}

/// "" for the plain names when all are free, else the first free "_k".
std::string freeSuffix(const fs::path& folder) {
  for (int k = 0; k < 100000; ++k) {
    const std::string suffix = k == 0 ? "" : fmt::format("_{}", k);
    bool free = true;
    for (int f = 0; f < kFiles && free; ++f)
      free = !taken(folder / (kStems[f] + suffix + kExtensions[f]));
    if (free) return suffix;
  }
  throw std::runtime_error(fmt::format("save_map: no free file name left in '{}'", folder.string()));
}

std::vector<MapPoint> mapPoints(const registration::PointCloud& cloud) {
  std::vector<MapPoint> points;
  points.reserve(cloud.size());
  for (const auto& p : cloud) points.push_back({p.x(), p.y(), p.z(), 0.f});
  return points;
}

}  // namespace

SavedMap saveMap(const KeyframeSnapshot& keyframes, const std::string& folder, double resolution) {
  if (keyframes.empty()) throw std::runtime_error("save_map: no keyframes yet, nothing to save");
  if (folder.empty()) throw std::runtime_error("save_map: no destination folder given");
  const fs::path dir(folder);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (!fs::is_directory(dir))
    throw std::runtime_error(fmt::format("save_map: cannot use '{}' as a folder{}", folder,
                                         ec ? ": " + ec.message() : ""));
  const std::string suffix = freeSuffix(dir);
  auto path = [&](int f) { return (dir / (kStems[f] + suffix + kExtensions[f])).string(); };

  SavedMap saved;
  const std::vector<std::size_t> all = allKeyframes(keyframes);
  const CloudMember members[] = {&KeyframeClouds::cloud, &KeyframeClouds::edges, &KeyframeClouds::planes};
  for (int f = 0; f < 3; ++f) {
    const std::vector<MapPoint> points = mapPoints(worldCloud(keyframes, all, members[f], resolution));
    if (f == 0) saved.cloud_points = points.size();
    writePcd(path(f), points);
    saved.files.push_back(path(f));
  }
  Trajectory poses;
  for (const auto& kf : keyframes) poses.push_back({kf.t, kf.T_world_imu});
  writeTrajectory(path(3), poses, TrajectoryFormat::Tum);
  saved.files.push_back(path(3));
  return saved;
}

}  // namespace liosam::node
