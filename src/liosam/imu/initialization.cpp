#include "liosam/imu/initialization.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "liosam/core/so3.hpp"

namespace liosam::imu {
namespace {

struct WindowStats {
  Vec3 mean_gyro = Vec3::Zero(), mean_acc = Vec3::Zero();
  Vec3 std_gyro = Vec3::Zero(), std_acc = Vec3::Zero();
};

WindowStats statsOf(const std::vector<ImuSample>& s) {
  WindowStats w;
  for (const ImuSample& x : s) {
    w.mean_gyro += x.gyro;
    w.mean_acc += x.acc;
  }
  const double n = static_cast<double>(s.size());
  w.mean_gyro /= n;
  w.mean_acc /= n;
  Vec3 var_g = Vec3::Zero(), var_a = Vec3::Zero();
  for (const ImuSample& x : s) {
    var_g += (x.gyro - w.mean_gyro).cwiseAbs2();
    var_a += (x.acc - w.mean_acc).cwiseAbs2();
  }
  w.std_gyro = (var_g / std::max(1.0, n - 1.0)).cwiseSqrt();
  w.std_acc = (var_a / std::max(1.0, n - 1.0)).cwiseSqrt();
  return w;
}

std::vector<ImuSample> window(const ImuBuffer& imu, double t0, double t1) {
  std::vector<ImuSample> out;
  for (const ImuSample& s : imu.samples()) {
    if (s.t >= t0 && s.t <= t1) out.push_back(s);
  }
  return out;
}

/// Mean specific force expressed in the body frame at the last sample, rotating each one
/// with the gyro integrated (midpoint) from it to the end.
Vec3 motionCompensatedSpecificForce(const std::vector<ImuSample>& s) {
  // q_k = R_first^T R_k; f in the frame of the last sample = q_last^T q_k f_k.
  std::vector<Quat> q(s.size(), Quat::Identity());
  for (std::size_t k = 1; k < s.size(); ++k) {
    const Vec3 w = 0.5 * (s[k - 1].gyro + s[k].gyro);
    q[k] = (q[k - 1] * so3::exp(Vec3(w * (s[k].t - s[k - 1].t)))).normalized();
  }
  Vec3 sum = Vec3::Zero();
  for (std::size_t k = 0; k < s.size(); ++k) sum += q.back().conjugate() * (q[k] * s[k].acc);
  return sum / static_cast<double>(s.size());
}

Quat withoutYaw(const Quat& q) {
  const Mat3 R = q.toRotationMatrix();
  const double yaw = std::atan2(R(1, 0), R(0, 0));
  return (Eigen::AngleAxisd(-yaw, Vec3::UnitZ()) * q).normalized();
}

bool validOrientation(const ImuSample& s) {
  return s.orientation && std::abs(s.orientation->norm() - 1.0) < 0.1;
}

}  // namespace

Quat tiltFromSpecificForce(const Vec3& f) {
  const double roll = std::atan2(f.y(), f.z());
  const double pitch = std::atan2(-f.x(), std::hypot(f.y(), f.z()));
  return Quat(Eigen::AngleAxisd(pitch, Vec3::UnitY()) * Eigen::AngleAxisd(roll, Vec3::UnitX()));
}

InitialState initializeState(const ImuBuffer& imu, double t, const ImuConfig& cfg,
                             const ExtrinsicConfig& extrinsic, const InitializationOptions& opt) {
  const std::vector<ImuSample> still_window = window(imu, t - opt.static_window, t);
  if (still_window.size() < opt.min_samples) {
    throw std::runtime_error(fmt::format(
        "IMU initialization at t={:.6f}: {} samples in the {:.2f} s before it, need {}", t,
        still_window.size(), opt.static_window, opt.min_samples));
  }
  const WindowStats ws = statsOf(still_window);
  const double rate = cfg.rate > 0.0 ? cfg.rate : ImuConfig{}.rate;
  const double gyro_limit = std::max(opt.max_gyro_std, 3.0 * cfg.gyr_noise * std::sqrt(rate));
  const double acc_limit = std::max(opt.max_acc_std, 3.0 * cfg.acc_noise * std::sqrt(rate));
  InitialState out;
  out.static_start = ws.std_gyro.maxCoeff() < gyro_limit && ws.std_acc.maxCoeff() < acc_limit &&
                     ws.mean_gyro.norm() < opt.max_static_gyro &&
                     std::abs(ws.mean_acc.norm() - cfg.gravity) < opt.max_gravity_error;

  NavState& s = out.state;
  s.t = t;
  double tilt_sigma = 0.0;
  double yaw_sigma = opt.gauge_sigma;
  Mat9 sb = Mat9::Zero();
  if (out.static_start) {
    const double n = static_cast<double>(still_window.size());
    s.q = tiltFromSpecificForce(ws.mean_acc);
    s.bias.gyr = ws.mean_gyro;
    const double acc_mean_sigma = ws.std_acc.maxCoeff() / std::sqrt(n);
    tilt_sigma = std::hypot(acc_mean_sigma, opt.acc_bias_sigma) / cfg.gravity;
    sb.block<3, 3>(0, 0).diagonal().setConstant(std::pow(opt.static_velocity_sigma, 2));
    const Vec3 gyr_sigma =
        (ws.std_gyro / std::sqrt(n)).cwiseMax(Vec3::Constant(opt.min_gyr_bias_sigma));
    sb.block<3, 3>(6, 6).diagonal() = gyr_sigma.cwiseAbs2();
    out.samples_used = still_window.size();
  } else {
    const std::vector<ImuSample> moving = window(imu, t - opt.moving_window, t);
    s.q = tiltFromSpecificForce(motionCompensatedSpecificForce(moving));
    tilt_sigma = std::atan(opt.moving_max_mean_acc / cfg.gravity);
    sb.block<3, 3>(0, 0).diagonal().setConstant(std::pow(opt.moving_velocity_sigma, 2));
    sb.block<3, 3>(6, 6).diagonal().setConstant(std::pow(opt.moving_gyr_bias_sigma, 2));
    out.samples_used = moving.size();
    spdlog::info("IMU initialization at t={:.6f}: not still; gravity from {} samples of "
                 "motion-compensated specific force, zero gyro bias prior", t, moving.size());
  }
  sb.block<3, 3>(3, 3).diagonal().setConstant(std::pow(opt.acc_bias_sigma, 2));

  const ImuSample at_t = imu.sampleAt(t);
  if (cfg.use_orientation && validOrientation(at_t)) {
    const Quat reported =
        (*at_t.orientation * Quat(extrinsic.R_orientation_correction)).normalized();
    const Quat yaw = opt.use_orientation_yaw ? Quat(reported * withoutYaw(reported).conjugate())
                                             : Quat::Identity();
    if (out.static_start) {
      // A still accelerometer gives the tilt the IMU's own integration is consistent with;
      // the reported orientation contributes its heading only.
      s.q = yaw * withoutYaw(s.q);
    } else {
      s.q = yaw * withoutYaw(reported);
      tilt_sigma = opt.orientation_tilt_sigma;
    }
    if (opt.use_orientation_yaw) yaw_sigma = opt.orientation_yaw_sigma;
    out.used_orientation = opt.use_orientation_yaw || !out.static_start;
  } else if (cfg.use_orientation && at_t.orientation) {
    spdlog::warn("IMU initialization at t={:.6f}: reported orientation is not a unit "
                 "quaternion; using the accelerometer", t);
  }
  s.q.normalize();

  // Tilt and yaw uncertainty are about world axes; the manifold perturbs in the body frame:
  // R Exp(d_body) = Exp(R d_body) R, so Sigma_body = R^T Sigma_world R.
  const Mat3 R = s.q.toRotationMatrix();
  const Vec3 world_var(tilt_sigma * tilt_sigma, tilt_sigma * tilt_sigma, yaw_sigma * yaw_sigma);
  out.pose_covariance.setZero();
  out.pose_covariance.block<3, 3>(0, 0).diagonal().setConstant(opt.gauge_sigma * opt.gauge_sigma);
  out.pose_covariance.block<3, 3>(3, 3) = R.transpose() * world_var.asDiagonal() * R;
  out.speed_bias_covariance = sb;
  return out;
}

}  // namespace liosam::imu
