#include "liosam/node/map_publisher.hpp"

#include <sensor_msgs/PointCloud2.h>

#include "liosam/node/map_clouds.hpp"
#include "liosam/node/ros_messages.hpp"

namespace liosam::node {

MapPublisher::MapPublisher(ros::NodeHandle& nh, const KeyframeStore& store, const NodeSetup& setup)
    : store_(store), setup_(setup) {
  local_pub_ = nh.advertise<sensor_msgs::PointCloud2>("lio_sam/mapping/map_local", 1);
  global_pub_ = nh.advertise<sensor_msgs::PointCloud2>("lio_sam/mapping/map_global", 1);
  thread_ = std::thread([this] { run(); });
}

MapPublisher::~MapPublisher() { stop(); }

void MapPublisher::keyframesChanged(double stamp) {
  stamp_ = stamp;
  wake_.notify_one();
}

void MapPublisher::stop() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void MapPublisher::run() {
  using Clock = std::chrono::steady_clock;
  const auto period = [](double s) { return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s)); };
  const auto local_period = period(setup_.params.local_map_period);
  const auto global_period = period(setup_.params.global_map_period);
  auto next_local = Clock::now(), next_global = Clock::now();
  std::uint64_t local_version = 0, global_version = 0;
  std::unique_lock<std::mutex> lock(mutex_);
  while (!stopping_) {
    wake_.wait_until(lock, std::min(next_local, next_global), [this] { return stopping_; });
    if (stopping_) break;
    lock.unlock();
    const auto now = Clock::now();
    const std::uint64_t version = store_.version();
    if (now >= next_local) {
      next_local = now + local_period;
      if (version != local_version && local_pub_.getNumSubscribers() > 0) {
        publishLocal();
        local_version = version;
      }
    }
    if (now >= next_global) {
      next_global = now + global_period;
      if (version != global_version && global_pub_.getNumSubscribers() > 0) {
        publishGlobal();
        global_version = version;
      }
    }
    lock.lock();
  }
}

void MapPublisher::publishLocal() {
  const KeyframeSnapshot snapshot = store_.snapshot();
  const Config& c = setup_.config;
  const auto recent = lastKeyframes(snapshot, static_cast<std::size_t>(c.mapping.sub_keyframes));
  registration::PointCloud map = worldCloud(snapshot, recent, &KeyframeClouds::edges, c.features.mapping_corner_leaf);
  const registration::PointCloud planes =
      worldCloud(snapshot, recent, &KeyframeClouds::planes, c.features.mapping_surf_leaf);
  map.insert(map.end(), planes.begin(), planes.end());
  local_pub_.publish(toCloudMsg(map, stamp_, setup_.params.odom_frame));
}

void MapPublisher::publishGlobal() {
  const KeyframeSnapshot snapshot = store_.snapshot();
  const NodeParams& p = setup_.params;
  const auto near = keyframesNear(snapshot, p.global_map_radius, p.global_map_density);
  global_pub_.publish(toCloudMsg(worldCloud(snapshot, near, &KeyframeClouds::cloud, p.global_map_leaf),
                                 stamp_, p.odom_frame));
}

}  // namespace liosam::node
