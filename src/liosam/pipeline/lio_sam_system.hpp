#pragma once
// The whole estimator behind one door, shared by the offline `liosam run` and the ROS1 node:
// measurements go in as they arrive (any interleaving), results come out of process() at
// defined points of the stream, so the same input gives the same output whether it comes
// from a bag or from live topics.
//
// Per scan, in stream order: the lidar-inertial odometry (odometry/) processes it; when it
// made a keyframe, the global graph (graph/) takes it with the GPS fixes received so far and
// looks for loops; when the graph moves keyframes, the odometry is corrected before the next
// scan. Scans are handed to the odometry one at a time so that a correction always lands
// between the same two scans, however the stream is chunked. Every result also goes through
// the extrinsic check (extrinsic_check.hpp), which logs one error if the data disagree with
// the configured lidar-IMU rotation.
#include <deque>
#include <optional>
#include <string>
#include <vector>

#include "liosam/core/config.hpp"
#include "liosam/graph/global_graph.hpp"
#include "liosam/odometry/lidar_inertial_odometry.hpp"
#include "liosam/pipeline/corrected_trajectory.hpp"
#include "liosam/pipeline/extrinsic_check.hpp"

namespace liosam::pipeline {

class LioSamSystem {
 public:
  explicit LioSamSystem(const Config& config);

  void addImu(const ImuSample& sample) { odometry_.addImu(sample); }
  /// Throws std::invalid_argument for a scan that contradicts the lidar configuration
  /// (frontend::prepareScan).
  void addScan(const LidarScan& scan) { scans_.push_back(frontend::prepareScan(scan, config_)); }
  /// A scan already through frontend::prepareScan with this system's configuration.
  void addScan(frontend::PreparedScan scan) { scans_.push_back(std::move(scan)); }
  /// A GNSS fix (NavSatFix or local odometry); ignored when GPS is disabled.
  void addGps(const GpsFix& fix) { graph_.addGps(fix); }
  /// Results of the scans the IMU now covers, in stream order (all pending when `flush`).
  /// Each result is the odometry's estimate when the scan was processed (what a robot
  /// publishes online); correctedTrajectory() has them after every later correction.
  std::vector<odometry::ScanResult> process(bool flush = false);

  const Config& config() const { return config_; }
  /// Keyframes with their clouds; poses as last corrected in the odometry.
  const std::vector<odometry::Keyframe>& keyframes() const { return odometry_.keyframes(); }
  /// Hands over keyframe `id`'s full cloud, freeing it here (odometry::takeKeyframeCloud);
  /// only once process() has returned the keyframe's scan (the graph and the extrinsic
  /// check read the cloud there).
  frontend::PointCloud takeKeyframeCloud(int id) { return odometry_.takeKeyframeCloud(id); }
  /// The graph's current estimate of every keyframe's T_world_imu (the best poses).
  const std::vector<Pose>& keyframePoses() const { return graph_.poses(); }
  /// Every processed scan at its header stamp, moved with its keyframe's correction.
  Trajectory correctedTrajectory() const { return trajectory_.poses(graph_.poses()); }
  const odometry::OdometryCounters& counters() const { return odometry_.counters(); }
  graph::GraphCounters graphCounters() const { return graph_.counters(); }
  const graph::GlobalGraph& graph() const { return graph_; }
  const imu::ImuBuffer& imu() const { return odometry_.imu(); }
  /// How many times the graph moved the keyframes (loop or GPS correction).
  std::size_t corrections() const { return corrections_; }
  const ExtrinsicCheck& extrinsicCheck() const { return extrinsic_check_; }
  /// The extrinsic check's error, once the data were found to disagree with the extrinsic.
  const std::optional<std::string>& extrinsicError() const { return extrinsic_error_; }

 private:
  /// The graph takes the new keyframes (and GPS, loops); a correction goes to the odometry.
  /// `final`: the end of the stream, where loop factors still unsolved are solved.
  void updateGraph(bool final = false);

  Config config_;
  odometry::LidarInertialOdometry odometry_;
  graph::GlobalGraph graph_;
  std::deque<frontend::PreparedScan> scans_;
  CorrectedTrajectory trajectory_;
  std::size_t corrections_ = 0;
  ExtrinsicCheck extrinsic_check_;
  std::optional<std::string> extrinsic_error_;
};

}  // namespace liosam::pipeline
