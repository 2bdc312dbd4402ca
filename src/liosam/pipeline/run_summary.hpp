#pragma once
// The run summary: per-stage timings (median, p99, max per scan), counts of what happened,
// as JSON for summary.json and the terminal.
#include <vector>

#include <nlohmann/json.hpp>

#include "liosam/graph/global_graph.hpp"
#include "liosam/imu/imu_buffer.hpp"
#include "liosam/io/bag_reader.hpp"
#include "liosam/odometry/lidar_inertial_odometry.hpp"
#include "liosam/pipeline/extrinsic_check.hpp"

namespace liosam::pipeline {

/// Median, 99th percentile and maximum of a series (0 for an empty one).
nlohmann::json percentiles(std::vector<double> values);

class RunStatistics {
 public:
  void add(const odometry::ScanResult& result);
  std::size_t scans() const { return total_ms_.size(); }
  nlohmann::json toJson() const;

 private:
  std::vector<double> frontend_ms_, registration_ms_, window_ms_, map_ms_, graph_ms_, total_ms_;
  std::vector<double> iterations_, map_searches_;  // of the scans that were registered
  std::size_t degenerate_ = 0;
  std::size_t not_converged_ = 0;  // registered scans that ran out of iterations
};

nlohmann::json countersToJson(const odometry::OdometryCounters& counters);
nlohmann::json readStatsToJson(const io::ReadStats& stats);
nlohmann::json imuStatsToJson(const imu::ImuBuffer& buffer);
nlohmann::json graphCountersToJson(const graph::GraphCounters& counters);
nlohmann::json extrinsicCheckToJson(const ExtrinsicCheckStats& stats);

/// A few lines for the terminal at the end of a run.
std::string formatSummary(const nlohmann::json& summary);

}  // namespace liosam::pipeline
