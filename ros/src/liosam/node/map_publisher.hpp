#pragma once
// lio_sam/mapping/map_local and map_global on their own thread, at wall-clock periods
// (~local_map_period, ~global_map_period), built from the KeyframeStore only when the
// keyframes changed and someone subscribes, so the estimator never waits for them.
//   map_local:  edges + planes of the local map (the last subKeyframeCount keyframes), at the
//               mapping leaves;
//   map_global: keyframe clouds near the newest keyframe (globalMapVisualization* keys).
#include <atomic>
#include <condition_variable>
#include <mutex>
#include <thread>

#include <ros/ros.h>

#include "liosam/node/keyframe_store.hpp"
#include "liosam/node/node_params.hpp"

namespace liosam::node {

class MapPublisher {
 public:
  /// Advertises both topics on `nh` and starts the thread; `store` must outlive this.
  MapPublisher(ros::NodeHandle& nh, const KeyframeStore& store, const NodeSetup& setup);
  ~MapPublisher();
  MapPublisher(const MapPublisher&) = delete;
  MapPublisher& operator=(const MapPublisher&) = delete;

  /// The keyframes changed; `stamp` (the newest scan's) stamps the next messages.
  void keyframesChanged(double stamp);
  /// Joins the thread. Idempotent.
  void stop();

 private:
  void run();
  void publishLocal();
  void publishGlobal();

  const KeyframeStore& store_;
  const NodeSetup& setup_;
  ros::Publisher local_pub_, global_pub_;
  std::atomic<double> stamp_{0.0};
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stopping_ = false;
  std::thread thread_;
};

}  // namespace liosam::node
