#include "liosam/imu/imu_noise.hpp"

#include <cmath>

#include <spdlog/spdlog.h>

namespace liosam::imu {
namespace {

double clamped(double value, const char* key) {
  if (std::isfinite(value) && value >= ImuConfig::kNoiseFloor) return value;
  spdlog::warn("IMU noise {} = {} is not usable; clamped to {:g}", key, value,
               ImuConfig::kNoiseFloor);
  return ImuConfig::kNoiseFloor;
}

}  // namespace

ImuNoise clampNoise(const ImuNoise& noise) {
  ImuNoise out;
  out.acc = clamped(noise.acc, "imuAccNoise");
  out.gyr = clamped(noise.gyr, "imuGyrNoise");
  out.acc_bias = clamped(noise.acc_bias, "imuAccBiasN");
  out.gyr_bias = clamped(noise.gyr_bias, "imuGyrBiasN");
  return out;
}

ImuNoise noiseFromConfig(const ImuConfig& config) {
  ImuNoise n;
  n.acc = config.acc_noise;
  n.gyr = config.gyr_noise;
  n.acc_bias = config.acc_bias_noise;
  n.gyr_bias = config.gyr_bias_noise;
  return clampNoise(n);
}

}  // namespace liosam::imu
