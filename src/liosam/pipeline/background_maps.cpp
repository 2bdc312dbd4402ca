#include "liosam/pipeline/background_maps.hpp"

#include <utility>

#include <sys/resource.h>
#include <unistd.h>

#include <spdlog/spdlog.h>

#include "liosam/pipeline/world_map.hpp"

namespace liosam::pipeline {

BackgroundMaps::BackgroundMaps(double leaf, const Pose& T_imu_lidar)
    : leaf_(leaf), T_imu_lidar_(T_imu_lidar), thread_([this] { work(); }) {}

BackgroundMaps::~BackgroundMaps() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopped_ = true;
    closed_ = true;
    queue_.clear();
  }
  wake_.notify_one();
  if (thread_.joinable()) thread_.join();
}

void BackgroundMaps::add(int id, const Pose& T_world_imu, registration::PointCloud cloud,
                         registration::PointCloud edges, registration::PointCloud planes) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (stopped_ || closed_) return;
    queue_.push_back({id, T_world_imu, std::move(cloud), std::move(edges), std::move(planes)});
  }
  wake_.notify_one();
}

void BackgroundMaps::stop() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (stopped_) return;
    stopped_ = true;
    queue_.clear();
  }
  wake_.notify_one();
}

void BackgroundMaps::work() {
  // The lowest priority: the thread takes only what the estimator's threads leave idle.
  setpriority(PRIO_PROCESS, static_cast<id_t>(gettid()), 19);
  WorldMap cloud(leaf_), edges(leaf_), planes(leaf_);
  for (;;) {
    Item item;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [&] { return stopped_ || closed_ || !queue_.empty(); });
      if (stopped_) break;
      if (queue_.empty()) {  // closed and drained
        maps_ = {cloud.takePoints(), edges.takePoints(), planes.takePoints()};
        return;
      }
      item = std::move(queue_.front());
      queue_.pop_front();
    }
    try {
      if (item.id != static_cast<int>(poses_.size())) throw std::logic_error("keyframes out of order");
      const Pose T_world_lidar = item.T_world_imu * T_imu_lidar_;
      cloud.add(item.cloud, T_world_lidar);
      edges.add(item.edges, T_world_lidar);
      planes.add(item.planes, T_world_lidar);
      poses_.push_back(item.T_world_imu);
    } catch (const std::exception& e) {
      spdlog::warn("maps during the run: {}; they are built at the end instead", e.what());
      failed_ = true;
      break;
    }
  }
  // Stopped or failed: free the memory now, the maps are built at the end.
  poses_.clear();
}

std::optional<SavedMaps> BackgroundMaps::finish(const std::vector<Pose>& final_poses) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    closed_ = true;
  }
  wake_.notify_one();
  if (thread_.joinable()) thread_.join();
  if (stopped_ || failed_ || poses_.size() != final_poses.size()) return std::nullopt;
  for (std::size_t i = 0; i < poses_.size(); ++i)
    if (poses_[i].matrix() != final_poses[i].matrix()) return std::nullopt;
  return std::move(maps_);
}

}  // namespace liosam::pipeline
