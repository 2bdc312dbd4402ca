#pragma once
// LIO-odom: the paper's lidar-inertial odometry for one stream of IMU samples and scans.
// Per scan: IMU prediction from the newest estimated state -> de-skew and features
// (frontend) -> scan-to-map registration against the local map of the n most recent
// keyframes (registration) -> the tightly-coupled sliding window with IMU and lidar factors
// (sliding_window.hpp) -> keyframe selection and local-map update.
//
// Scans wait until the IMU covers their last point, so the result does not depend on how
// the stream is chunked: offline runs are deterministic.
#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "liosam/core/config.hpp"
#include "liosam/frontend/front_end.hpp"
#include "liosam/imu/imu_buffer.hpp"
#include "liosam/imu/imu_noise.hpp"
#include "liosam/imu/nav_state.hpp"
#include "liosam/odometry/keyframe_selector.hpp"
#include "liosam/odometry/sliding_window.hpp"
#include "liosam/registration/local_map.hpp"
#include "liosam/registration/scan_matcher.hpp"
#include "liosam/registration/sub_keyframes.hpp"

namespace liosam::odometry {

/// A keyframe: its optimized pose and its clouds in its own (scan-end lidar) frame.
struct Keyframe {
  int id = 0;
  double t = 0.0;
  Pose T_world_imu = Pose::Identity();
  Pose T_world_lidar = Pose::Identity();
  frontend::PointCloud edges, planes;
  /// The full de-skewed cloud at the map leaf (empty once handed over: takeKeyframeCloud).
  frontend::PointCloud cloud;
  /// Registration information of the scan (tangent [dp world, dtheta lidar]).
  Matrix6d information = Matrix6d::Zero();
};

enum class ScanStatus { Initialized, Tracked, ImuOnly, Reinitialized };

/// Milliseconds spent on one scan by stage. frontend_ms includes frontend::prepareScan,
/// which an offline run (pipeline::runBag) does ahead on its reading thread, so the
/// stages add up to the scan's cost, not to its latency on the estimator's thread.
struct ScanTimings {
  double frontend_ms = 0.0, registration_ms = 0.0, window_ms = 0.0, map_ms = 0.0, total_ms = 0.0;
  /// Global graph (GPS, loops, correction) after this scan; set by pipeline::LioSamSystem,
  /// which also adds it to total_ms.
  double graph_ms = 0.0;
};

struct ScanResult {
  double stamp = 0.0;                 // the scan's header stamp
  Pose T_world_imu_at_stamp = Pose::Identity();
  imu::NavState state;                // optimized, at the scan-end time
  /// Gravity in the map frame that the state goes with: the configured vector, or the
  /// window's estimate with estimateGravityTilt. Propagating the state needs this one.
  Vec3 gravity = Vec3::Zero();
  ScanStatus status = ScanStatus::Tracked;
  bool degenerate = false;
  std::optional<int> keyframe_id;     // set when the scan became a keyframe
  registration::RegistrationResult registration;
  /// The registration's information with unmeasured translations marginalized out
  /// (registration::marginalizeWeakTranslation): what the estimator's lidar factor uses.
  Matrix6d lidar_information = Matrix6d::Zero();
  frontend::FrontEndStats frontend;
  ScanTimings timings;
};

struct OdometryCounters {
  std::size_t scans = 0, keyframes = 0, degenerate = 0, imu_only = 0, reinitializations = 0;
  std::size_t waiting_for_imu = 0;  // scans dropped before the IMU could initialize
  std::size_t constant_velocity_deskew = 0;
  std::size_t imu_gap_scans = 0;  // predicted at constant velocity across a long IMU gap
  /// Keyframes made from unregistered scans where the map did not reach (after a lidar
  /// outage the platform can be far from every keyframe; without one nothing registers).
  std::size_t map_reseeds = 0;
  /// Registered scans with at least one translation direction left to the IMU.
  std::size_t unconstrained_translation = 0;
};

class LidarInertialOdometry {
 public:
  explicit LidarInertialOdometry(const Config& config);

  void addImu(const ImuSample& sample);
  void addScan(const LidarScan& scan);
  /// A scan already through frontend::prepareScan (e.g. on a reading thread).
  void addScan(frontend::PreparedScan scan);
  /// Processes the queued scans that the IMU now covers (all of them when `flush`).
  std::vector<ScanResult> process(bool flush = false);

  const std::vector<Keyframe>& keyframes() const { return keyframes_; }
  const OdometryCounters& counters() const { return counters_; }
  const imu::ImuBuffer& imu() const { return imu_; }
  bool initialized() const { return !window_.empty(); }
  /// Scans added and not yet processed (waiting for the IMU to cover them).
  std::size_t pendingScans() const { return pending_.size(); }
  /// Replaces the keyframe poses (e.g. after a loop closure), rebuilds the local map and
  /// moves the estimator's state by the correction of the newest keyframe.
  void correctKeyframes(const std::vector<Pose>& T_world_imu);
  /// Hands over keyframe `id`'s full cloud (the estimator never reads it after the
  /// keyframe's scan) and frees its memory; the keyframe keeps an empty cloud. An offline
  /// run keeps these clouds on disk instead (output/keyframe_cloud_file.hpp).
  frontend::PointCloud takeKeyframeCloud(int id);

 private:
  std::optional<ScanResult> processScan(const frontend::PreparedScan& scan);
  std::optional<ScanResult> initialize(const frontend::PreparedScan& scan);
  /// Restarts the window at `state` with a wide prior after a failure or a correction.
  void restart(const imu::NavState& state, const std::optional<LidarMeasurement>& lidar);
  /// LIO-SAM's feature gate: enough edges or enough planes (either kind suffices).
  bool enoughFeatures(const frontend::Features& features) const;
  /// Keyframe decision, local map, IMU pruning and counting, once result.state is final.
  void finishScan(ScanResult& result, const frontend::Features& features,
                  const std::optional<LidarMeasurement>& lidar);
  void addKeyframe(ScanResult& result, const frontend::Features& features,
                   const Matrix6d& information);
  /// The local map holds the sub-keyframes around the newest keyframe (sub_keyframes.hpp).
  void updateLocalMap();

  Config config_;
  imu::ImuNoise noise_;
  imu::ImuBuffer imu_;
  SlidingWindow window_;
  registration::LocalMap local_map_;
  registration::SubKeyframeIndex sub_keyframes_;
  registration::MatcherParams matcher_;
  KeyframeSelector selector_;
  std::deque<frontend::PreparedScan> pending_;
  std::vector<Keyframe> keyframes_;
  std::optional<StampedPose> previous_lidar_pose_;  // for the constant-velocity fallback
  std::optional<StampedPose> last_lidar_pose_;
  OdometryCounters counters_;
  bool last_scan_across_gap_ = false;  // warn once per IMU gap
  /// Registered scans that measured every translation: until there are enough, the biases
  /// are not known well enough for the IMU to carry a direction alone.
  std::size_t fully_measured_scans_ = 0;
  /// The previous registered scan had a translation held (hysteresis of the weak test).
  bool last_scan_held_ = false;
};

}  // namespace liosam::odometry
