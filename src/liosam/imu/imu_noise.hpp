#pragma once
// Noise parameters of the IMU used by preintegration, with zero/invalid values clamped.
#include "liosam/core/config.hpp"

namespace liosam::imu {

/// Continuous-time noise densities; the discrete variance of one sample over dt is
/// density^2 / dt (white noise), and of the bias random walk over dt is density^2 * dt.
struct ImuNoise {
  double acc = 3.9939570888238808e-03;       // m/s^2/sqrt(Hz)
  double gyr = 1.5636343949698187e-03;       // rad/s/sqrt(Hz)
  double acc_bias = 6.4356659353532566e-05;  // m/s^3/sqrt(Hz)
  double gyr_bias = 3.5640318696367613e-05;  // rad/s^2/sqrt(Hz)
};

/// The densities of `config`; any value that is not > ImuConfig::kNoiseFloor (zero,
/// negative, NaN) is replaced by the floor with a spdlog warning naming the config key.
ImuNoise noiseFromConfig(const ImuConfig& config);

/// The same clamping applied to an ImuNoise built by hand.
ImuNoise clampNoise(const ImuNoise& noise);

}  // namespace liosam::imu
