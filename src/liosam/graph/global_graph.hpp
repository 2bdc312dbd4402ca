#pragma once
// The global keyframe graph behind LIO-SAM's map (paper Sec. III): the lidar odometry's
// keyframes as pose nodes joined by relative-pose factors, plus GPS factors and loop
// closures, with the GPS-to-map alignment estimated in the graph (no magnetometer heading).
//
// Use, once per processed batch of scans (e.g. in pipeline::LioSamSystem):
//   for each GPS fix (stream order):        graph.addGps(fix);
//   if (graph.update(odometry.keyframes())) odometry.correctKeyframes(graph.poses());
// update() adds the keyframes it has not seen, tries GPS factors for keyframes whose fixes
// have arrived (a keyframe waits until a fix newer than it exists, or until the stream is
// max_time_gap past it), runs loop detection at LoopConfig::frequency of stream time, and
// re-solves the whole graph when a GPS or loop factor was added. Once the ENU frame is
// aligned, a fix must also agree with the estimate (innovation gate, gps_gate.hpp). When only odometry came,
// nothing is solved: each new node is placed on its odometry factor, which is optimal.
//
// Consistency with the odometry: the relative motion of a new keyframe is read from the
// odometry's own poses of it and of the previous keyframe (both in the odometry's current
// frame), so it is right whether or not the caller applied the last correction. Its roll and
// pitch, which the odometry observes absolutely through gravity, become a tilt factor
// (tilt_factor.hpp): corrections move yaw and position, not the direction of gravity.
// update() returns true when some keyframe moved by more than correction_translation /
// correction_rotation since the poses last reported; smaller changes are kept in poses()
// without asking the odometry to rebuild its map.
//
// Ablation (paper Table II): LIO-odom = GpsConfig::enable and LoopConfig::enable false;
// LIO-GPS = GPS only; LIO-SAM = both. Deterministic: no threads, no wall clock.
#include <optional>
#include <vector>

#include "liosam/core/config.hpp"
#include "liosam/graph/covariance_tracker.hpp"
#include "liosam/graph/gps_converter.hpp"
#include "liosam/graph/gps_gate.hpp"
#include "liosam/graph/loop_closure.hpp"
#include "liosam/graph/pose_graph.hpp"
#include "liosam/odometry/lidar_inertial_odometry.hpp"
#include "liosam/output/g2o_file.hpp"

namespace liosam::graph {

struct GlobalGraphParams {
  bool gps_enable = true;
  bool loop_enable = true;
  PoseGraphParams graph;
  InformationBounds odometry_bounds;
  /// The odometry factors' information is the keyframe's (odometry::kKeyframeInformationScale
  /// 0.01 x registration information) seen through the relative pose and clamped, then
  /// multiplied by this (sigmas x 0.082). Calibrated on full-length LIO-odom runs of the
  /// simulator (odometry of fe5de5d): keyframe pairs N apart, rms relative position error
  /// against ground truth divided by the rms sigma the unscaled factors predict for the chain
  /// between them (N = 50 / 200 / 500; medians of the per-pair ratios in brackets):
  ///   park 0.110 / 0.080 / 0.070 (0.094 / 0.069 / 0.058), campus 0.061 / 0.038 / 0.033
  ///   (0.050 / 0.033 / 0.030), drive 0.150 / 0.097 / 0.097 (0.070 / 0.055 / 0.038: a heavy
  ///   tail, its degenerate bridge); rotation 0.025-0.13. 1 / 0.08^2 = 156, 0.08 being the
  ///   median of the nine rms ratios (park then 1.4x overconfident at 50 keyframes, campus
  ///   1.3-2.4x conservative). The former 16 (calibrated on an odometry that drifted 2-4x more)
  ///   predicted ~3.5x the real drift: GPS fixes (sigma 1 m) were let in and pulled an odometry
  ///   better than them. Full-length LIO-GPS, 16 -> 150: campus ATE 0.276 -> 0.079 m,
  ///   end-to-end 0.989 -> 0.279 m (= LIO-odom); drive ATE 0.252 -> 0.324 m, end-to-end
  ///   0.574 -> 0.877 m (= LIO-odom: its drift stays below the GPS noise).
  double odometry_information_scale = 150.0;
  /// rad, sigma of each keyframe's tilt factor (tilt_factor.hpp): the largest rms tilt error
  /// of LIO-odom keyframes against ground truth on the simulator's full scenarios (campus
  /// 0.16 deg, drive 0.15, park 0.45 with its odometry failure, 0.21 before it): 0.46 deg.
  double tilt_sigma = 0.008;
  GpsConverterParams gps;
  GpsGateParams gps_gate;  // once aligned, fixes far from the estimate are rejected
  LoopClosureParams loop;
  double loop_period = 1.0;  // s of stream time between loop searches (1 / LoopConfig::frequency; 0 = every keyframe)
  /// Fixes are collected until their horizontal spread (largest distance from their
  /// centroid) reaches this many metres; then the alignment is initialized in closed form
  /// and all of them become factors.
  double gps_alignment_spread = 15.0;
  /// A correction is reported (and the odometry rebuilds its map and restarts its window)
  /// only when some keyframe moved more than this since the last report.
  double correction_translation = 0.02;  // m
  double correction_rotation = 0.002;    // rad
};

GlobalGraphParams globalGraphParamsFrom(const Config& config);

struct GraphCounters {
  std::size_t keyframes = 0;
  std::size_t solves = 0;       // full re-solves
  /// Loop factors added without a re-solve: the graph already agreed with them to within
  /// the correction thresholds (repeated laps of the same streets).
  std::size_t loops_agreeing = 0;
  std::size_t corrections = 0;  // update() calls that returned true
  GpsCounters gps;
  std::size_t gps_pending = 0;  // fixes matched to keyframes, waiting for the alignment
  LoopCounters loops;
};

class GlobalGraph {
 public:
  explicit GlobalGraph(const Config& config);
  explicit GlobalGraph(const GlobalGraphParams& params);

  /// Buffers a fix (any kind; gated and counted, see gps_converter.hpp).
  void addGps(const GpsFix& fix);
  /// See the header comment. Throws std::invalid_argument when the keyframe ids are not
  /// 0, 1, 2, ... or the list is shorter than the keyframes already added.
  bool update(const std::vector<odometry::Keyframe>& keyframes);
  /// Solves if loop factors were added without a solve (loops_agreeing) since the last one,
  /// e.g. at the end of a run; returns true when that corrected a keyframe, as update().
  bool solvePending();

  /// Corrected T_world_imu of every keyframe added so far.
  const std::vector<Pose>& poses() const { return poses_; }
  int size() const { return graph_.size(); }
  GraphCounters counters() const;
  /// The ENU frame in the map, once GPS factors are in the graph.
  std::optional<GpsAlignment> gpsAlignment() const;
  /// The graph for g2o (graph_export.hpp): keyframes, odometry and loop edges, and with GPS
  /// an ENU-frame vertex with one position-only edge per GPS factor.
  PoseGraphExport exportGraph() const;
  const PoseGraph& poseGraph() const { return graph_; }

 private:
  /// Optimizes the whole graph and reports whether a keyframe moved (update()).
  bool solveAndReport();
  bool unsolved_loops_ = false;  // loop factors added since the last solve
  void addKeyframe(const std::vector<odometry::Keyframe>& keyframes, std::size_t index);
  /// GPS factors for keyframes whose fixes are in; returns whether one was added.
  bool processGps(double stream_time);
  bool tryAlignment();
  void addGpsFactor(int node, const LocalFix& fix);
  /// The fix with its covariance inflated for the error it shares with the previous GPS
  /// factor (correlationInflation, gps_converter.hpp).
  LocalFix correlated(const LocalFix& fix) const;
  /// gps_gate.hpp: nullopt when both fixes around the keyframe's time agree with the
  /// estimate, else the innovation (ENU) of `fix`, the one interpolated from them.
  std::optional<Vec3> gateRejection(int node, const LocalFix& fix) const;
  /// The estimated position (map) at time t: linear between the keyframes around t, at
  /// constant velocity past the newest (then `extrapolated` is how far, s).
  Vec3 positionAt(double t, double* extrapolated) const;
  /// Loop search for the newest keyframe when the period has passed; whether one was added.
  bool processLoops(const std::vector<odometry::Keyframe>& keyframes);

  GlobalGraphParams params_;
  PoseGraph graph_;
  CovarianceTracker covariance_;
  GpsConverter gps_;
  LoopDetector loops_;
  std::optional<double> last_loop_search_;
  std::vector<double> path_;   // cumulative odometry path length at each keyframe (m)
  std::vector<double> times_;  // keyframe times
  std::size_t gps_next_ = 0;   // first keyframe not yet tried for GPS
  std::vector<std::pair<int, LocalFix>> gps_pending_;  // before the alignment
  std::optional<Vec3> last_gps_enu_;
  std::optional<int> last_gps_node_;
  std::optional<double> last_gps_time_;  // of the newest GPS factor's fix  // keyframe of the newest GPS factor
  GpsAlignmentInformation alignment_information_;
  RejectionStreak gate_streak_;
  std::vector<Pose> poses_;           // current estimate
  std::vector<Pose> reported_poses_;  // as last reported by update() == true
  GraphCounters counters_;
};

}  // namespace liosam::graph
