#include "liosam/pipeline/extrinsic_check.hpp"

#include <cmath>
#include <utility>

#include <fmt/format.h>

#include "liosam/core/so3.hpp"
#include "liosam/pipeline/extrinsic_residuals.hpp"

namespace liosam::pipeline {
namespace {

constexpr double kRadToDeg = 180.0 / 3.141592653589793;
/// A rotation pair spans from an anchor scan to the first registered scan this far rotated
/// (rad): scan to scan, a slowly turning platform rotates by about its registration noise
/// (the simulated UGV's 0.2 deg per scan in the corridor gave a disagreement of 63 % with
/// the right extrinsic); the registration error does not grow with the span, the rotation
/// does.
constexpr double kMinPairRotation = 3.0 / kRadToDeg;
/// An anchor older than this (s) is replaced by the current scan without a pair: the gyro's
/// bias, integrated over the span, would weigh against the small rotation (the IMU is kept
/// for 2 s).
constexpr double kMaxSpan = 1.0;

}  // namespace

const char* toString(ExtrinsicVerdict verdict) {
  switch (verdict) {
    case ExtrinsicVerdict::Agrees: return "agrees";
    case ExtrinsicVerdict::Disagrees: return "disagrees";
    case ExtrinsicVerdict::NotJudged: break;
  }
  return "not judged";
}

double AgreementTest::disagreement() const {
  return signal_sq > 0.0 ? std::sqrt(residual_sq / signal_sq) : 0.0;
}

void AgreementTest::add(double signal_norm, double residual_norm) {
  ++samples;
  signal += signal_norm;
  signal_sq += signal_norm * signal_norm;
  residual_sq += residual_norm * residual_norm;
}

bool AgreementTest::judge(std::size_t min_samples, double min_signal, double max_disagreement) {
  if (verdict != ExtrinsicVerdict::NotJudged || samples < min_samples || signal < min_signal) return false;
  verdict = disagreement() <= max_disagreement ? ExtrinsicVerdict::Agrees : ExtrinsicVerdict::Disagrees;
  return true;
}

ExtrinsicCheck::ExtrinsicCheck(const Pose& T_imu_lidar, std::string config_source,
                               ExtrinsicCheckParams params)
    : R_imu_lidar_(T_imu_lidar.linear()), config_source_(std::move(config_source)), params_(params) {}

std::optional<std::string> ExtrinsicCheck::add(const odometry::ScanResult& result,
                                               const odometry::Keyframe& newest_keyframe,
                                               const imu::ImuBuffer& imu) {
  if (stats_.verdict != ExtrinsicVerdict::NotJudged) return std::nullopt;
  if (result.status == odometry::ScanStatus::Initialized) {
    // The first keyframe is the map's origin: the IMU's pose through the extrinsic.
    rotation_anchor_ = StampedPose{result.state.t, newest_keyframe.T_world_lidar};
    anchor_saturated_ = imu.stats().saturated;
    return checkGround(result, newest_keyframe);
  }
  if (result.status != odometry::ScanStatus::Tracked) {
    restart();
    return std::nullopt;
  }
  return checkRotation(StampedPose{result.state.t, result.registration.T_world_lidar}, imu);
}

std::optional<std::string> ExtrinsicCheck::checkGround(const odometry::ScanResult& result,
                                                       const odometry::Keyframe& first) {
  const std::optional<Plane> ground = largestPlane(first.cloud);
  if (!ground) return std::nullopt;
  const double angle = groundAngleDeg(*ground, result.state.q, R_imu_lidar_);
  stats_.ground_angle_deg = angle;
  if (angle <= params_.max_ground_angle_deg) return std::nullopt;
  stats_.verdict = ExtrinsicVerdict::Disagrees;
  return fmt::format(
      "t={:.3f}: the ground ({} points, the largest plane within 30 m) lies above the lidar "
      "for the IMU's gravity carried through {}: its normal is {:.0f} deg from up; the "
      "lidar-IMU rotation looks wrong (e.g. by 180 deg about a horizontal axis)",
      result.stamp, ground->inliers, keys(), angle);
}

std::optional<std::string> ExtrinsicCheck::checkRotation(const StampedPose& lidar, const imu::ImuBuffer& imu) {
  if (stats_.rotation.verdict != ExtrinsicVerdict::NotJudged) return std::nullopt;
  // A clipped gyro (ImuBuffer counts saturated samples) does not measure the rotation.
  const std::size_t saturated = imu.stats().saturated;
  if (!rotation_anchor_ || lidar.t - rotation_anchor_->t > kMaxSpan || saturated != anchor_saturated_) {
    rotation_anchor_ = lidar;
    anchor_saturated_ = saturated;
    return std::nullopt;
  }
  const Quat lidar_delta(rotation_anchor_->pose.linear().transpose() * lidar.pose.linear());
  const double rotation = so3::log(lidar_delta).norm();
  if (rotation < kMinPairRotation) return std::nullopt;
  const Quat imu_delta = gyroRotation(imu, rotation_anchor_->t, lidar.t);
  stats_.rotation.add(rotation, rotationResidual(lidar_delta, imu_delta, R_imu_lidar_));
  rotation_anchor_ = lidar;
  if (!stats_.rotation.judge(params_.min_rotation_pairs, params_.min_rotation_deg / kRadToDeg,
                             params_.max_disagreement))
    return std::nullopt;
  return judged(stats_.rotation, lidar.t);
}

std::optional<std::string> ExtrinsicCheck::judged(const AgreementTest& test, double t) {
  if (test.verdict == ExtrinsicVerdict::Agrees) {
    stats_.verdict = ExtrinsicVerdict::Agrees;
    return std::nullopt;
  }
  stats_.verdict = ExtrinsicVerdict::Disagrees;
  return fmt::format(
      "t={:.3f}: over {} pairs of registered scans ({:.0f} deg of rotation) the lidar's "
      "rotations and the gyro's carried through {} disagree by {:.0f} % rms; the lidar-IMU "
      "rotation looks wrong (e.g. by 180 deg about the vertical)",
      t, test.samples, test.signal * kRadToDeg, keys(), 100.0 * test.disagreement());
}

std::string ExtrinsicCheck::keys() const {
  return fmt::format("the extrinsic (extrinsicRot / T_imu_lidar in {})",
                     config_source_.empty() ? "the built-in defaults" : config_source_);
}

}  // namespace liosam::pipeline
