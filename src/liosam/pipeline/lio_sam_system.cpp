#include "liosam/pipeline/lio_sam_system.hpp"

#include <chrono>
#include <utility>

#include <spdlog/spdlog.h>

namespace liosam::pipeline {

LioSamSystem::LioSamSystem(const Config& config)
    : config_(config),
      odometry_(config),
      graph_(config),
      extrinsic_check_(config.extrinsic.T_imu_lidar, config.source) {}

std::vector<odometry::ScanResult> LioSamSystem::process(bool flush) {
  std::vector<odometry::ScanResult> results;
  while (!scans_.empty() || odometry_.pendingScans() > 0) {
    if (odometry_.pendingScans() == 0) {
      odometry_.addScan(std::move(scans_.front()));
      scans_.pop_front();
    }
    std::vector<odometry::ScanResult> one = odometry_.process(flush);
    if (one.empty()) {
      if (odometry_.pendingScans() > 0) break;  // waits for the IMU
      continue;                                  // dropped before initialization
    }
    odometry::ScanResult& result = one.front();
    trajectory_.add(result.stamp, result.T_world_imu_at_stamp, odometry_.keyframes().back());
    if (auto error = extrinsic_check_.add(result, odometry_.keyframes().back(), odometry_.imu())) {
      spdlog::error("{}", *error);
      extrinsic_error_ = std::move(error);
    }
    const auto start = std::chrono::steady_clock::now();
    if (result.keyframe_id) updateGraph();
    result.timings.graph_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    result.timings.total_ms += result.timings.graph_ms;
    results.push_back(std::move(result));
  }
  // The newest keyframe's GPS fix may have come after it: a last look at the end.
  if (flush && !odometry_.keyframes().empty()) updateGraph(/*final=*/true);
  return results;
}

void LioSamSystem::updateGraph(bool final) {
  bool moved = graph_.update(odometry_.keyframes());
  // Loops that agreed with the graph were added without a solve: the final estimate has them.
  if (final) moved = graph_.solvePending() || moved;
  if (!moved) return;
  odometry_.correctKeyframes(graph_.poses());
  extrinsic_check_.restart();
  ++corrections_;
}

}  // namespace liosam::pipeline
