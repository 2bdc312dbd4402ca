#include "liosam/pipeline/extrinsic_residuals.hpp"

#include <algorithm>
#include <cmath>

#include "liosam/core/so3.hpp"
#include "liosam/imu/preintegration.hpp"

namespace liosam::pipeline {
namespace {

constexpr double kRadToDeg = 180.0 / 3.141592653589793;

}  // namespace

double groundAngleDeg(const Plane& ground, const Quat& q_world_imu, const Mat3& R_imu_lidar) {
  const Vec3 up_lidar = R_imu_lidar.transpose() * (q_world_imu.conjugate() * Vec3::UnitZ());
  return std::acos(std::clamp(ground.normal.dot(up_lidar.normalized()), -1.0, 1.0)) * kRadToDeg;
}

Quat gyroRotation(const imu::ImuBuffer& imu, double t0, double t1) {
  return imu::Preintegration(imu.samplesCovering(t0, t1), t0, t1, imu::ImuBias{}, imu::ImuNoise{}).deltaR();
}

double rotationResidual(const Quat& lidar_delta, const Quat& imu_delta, const Mat3& R_imu_lidar) {
  const Quat R_il(R_imu_lidar);
  const Quat predicted = R_il.conjugate() * imu_delta * R_il;
  return so3::log(Quat(lidar_delta.conjugate() * predicted)).norm();
}

}  // namespace liosam::pipeline
