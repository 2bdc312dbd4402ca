#pragma once
// Does the data agree with the configured lidar-IMU rotation (extrinsicRot / T_imu_lidar)?
// A rotation wrong by 180 deg does not make registration fail: it makes the estimator fuse
// a lidar and an IMU that disagree, and the run diverges without a word. Two checks over
// the start of a run (extrinsic_residuals.hpp) catch it:
//  - ground: on the first scan, the largest plane near the lidar is the ground and the
//    lidar is above it, so the plane's normal (pointing at the lidar) must be the IMU's up
//    carried into the lidar frame by the extrinsic. Wrong by 180 deg about a horizontal
//    axis, the ground appears above the lidar (normal ~180 deg from up).
//  - rotation: between registered scans, the lidar's rotation from the registration must
//    equal the gyro's carried into the lidar frame (pairs with clipped gyro samples are
//    left out). Wrong by 180 deg about the vertical
//    (which leaves the ground below), the roll and pitch parts come out reversed. A
//    platform that only yaws (a vehicle on a gentle trail) has none to reverse: the check
//    stays "not judged" or, fed pure yaw, agrees; such an error is not caught.
// Either check failing is one error line naming the config keys; the verdicts and figures
// go to the run summary.
#include <cstddef>
#include <optional>
#include <string>

#include "liosam/imu/imu_buffer.hpp"
#include "liosam/odometry/lidar_inertial_odometry.hpp"

namespace liosam::pipeline {

enum class ExtrinsicVerdict { NotJudged, Agrees, Disagrees };
const char* toString(ExtrinsicVerdict verdict);

/// A residual against the signal it should match, over many samples.
struct AgreementTest {
  std::size_t samples = 0;
  double signal = 0.0;  // sum of |signal|
  double signal_sq = 0.0, residual_sq = 0.0;
  ExtrinsicVerdict verdict = ExtrinsicVerdict::NotJudged;
  /// rms(residual) / rms(signal): 0 when they agree, ~2 when the signal is reversed.
  double disagreement() const;
  void add(double signal_norm, double residual_norm);
  /// Sets the verdict once `min_samples` and `min_signal` are reached; true when it did.
  bool judge(std::size_t min_samples, double min_signal, double max_disagreement);
};

struct ExtrinsicCheckParams {
  /// The ground plane's normal further than this from the IMU's up: the ground is above.
  double max_ground_angle_deg = 120.0;
  /// Judged after this many pairs of registered scans (each rotated by >= 3 deg) and this
  /// much rotation in all.
  std::size_t min_rotation_pairs = 8;
  double min_rotation_deg = 30.0;
  /// Disagreement beyond which lidar and gyro disagree.
  double max_disagreement = 0.3;
};

struct ExtrinsicCheckStats {
  /// Angle (deg) between the first scan's ground normal and the IMU's up in the lidar
  /// frame; none when that scan had no plane.
  std::optional<double> ground_angle_deg;
  AgreementTest rotation;  // signal: the lidar's rotation between scans (rad)
  /// Disagrees when either check does, Agrees when the rotations agree.
  ExtrinsicVerdict verdict = ExtrinsicVerdict::NotJudged;
};

class ExtrinsicCheck {
 public:
  ExtrinsicCheck(const Pose& T_imu_lidar, std::string config_source, ExtrinsicCheckParams params = {});

  /// One processed scan and the newest keyframe (whose cloud is the first scan's when the
  /// result is the initialization). Returns the one-line error the moment the data are
  /// found to disagree with the extrinsic (once per run).
  std::optional<std::string> add(const odometry::ScanResult& result,
                                 const odometry::Keyframe& newest_keyframe, const imu::ImuBuffer& imu);
  /// The keyframes moved (a graph correction): the next registered scan starts a new pair.
  void restart() { rotation_anchor_.reset(); }
  const ExtrinsicCheckStats& stats() const { return stats_; }

 private:
  std::optional<std::string> checkGround(const odometry::ScanResult& result,
                                         const odometry::Keyframe& first);
  std::optional<std::string> checkRotation(const StampedPose& lidar, const imu::ImuBuffer& imu);
  /// Updates the overall verdict; the error line when `test` now disagrees.
  std::optional<std::string> judged(const AgreementTest& test, double t);
  std::string keys() const;

  Mat3 R_imu_lidar_;
  std::string config_source_;
  ExtrinsicCheckParams params_;
  ExtrinsicCheckStats stats_;
  std::optional<StampedPose> rotation_anchor_;  // T_world_lidar of a registered scan
  std::size_t anchor_saturated_ = 0;            // the IMU's saturated samples at the anchor
};

}  // namespace liosam::pipeline
