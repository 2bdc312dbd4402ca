#include "liosam/pipeline/lio_sam_system.hpp"

#include <chrono>

namespace liosam::pipeline {

LioSamSystem::LioSamSystem(const Config& config)
    : config_(config), odometry_(config), graph_(config) {}

std::vector<odometry::ScanResult> LioSamSystem::process(bool flush) {
  std::vector<odometry::ScanResult> results;
  while (!scans_.empty() || odometry_.pendingScans() > 0) {
    if (odometry_.pendingScans() == 0) {
      odometry_.addScan(scans_.front());
      scans_.pop_front();
    }
    std::vector<odometry::ScanResult> one = odometry_.process(flush);
    if (one.empty()) {
      if (odometry_.pendingScans() > 0) break;  // waits for the IMU
      continue;                                  // dropped before initialization
    }
    odometry::ScanResult& result = one.front();
    const std::vector<odometry::Keyframe>& keyframes = odometry_.keyframes();
    trajectory_.add(result.stamp, result.T_world_imu_at_stamp, keyframes.back());
    const auto start = std::chrono::steady_clock::now();
    if (result.keyframe_id && graph_.update(keyframes)) {
      odometry_.correctKeyframes(graph_.poses());
      ++corrections_;
    }
    result.timings.graph_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    result.timings.total_ms += result.timings.graph_ms;
    results.push_back(std::move(result));
  }
  // The newest keyframe's GPS fix may have come after it: a last look at the end.
  if (flush && !odometry_.keyframes().empty() && graph_.update(odometry_.keyframes())) {
    odometry_.correctKeyframes(graph_.poses());
    ++corrections_;
  }
  return results;
}

}  // namespace liosam::pipeline
