#pragma once
// IMU measurements from the analytic trajectory: gyro = body angular rate, accelerometer =
// specific force R^T (a - g) with g = (0, 0, -gravity), plus continuous-time white noise
// (discrete sigma = density / sqrt(dt)), bias random walks from a non-zero initial bias,
// host timestamp jitter, and for 9-axis units an orientation with a slowly wandering yaw.
#include <cstdint>
#include <string>

#include "liosam/core/config.hpp"
#include "liosam/core/types.hpp"
#include "liosam/sim/random.hpp"
#include "liosam/sim/trajectory_model.hpp"

namespace liosam::sim {

struct ImuParams {
  double rate = 200.0;        // Hz
  ImuConfig noise;            // densities (3DM-GX5-25) and gravity
  bool noisy = true;          // false: exact measurements, zero bias, no jitter
  Vec3 gyro_bias = Vec3(0.005, -0.004, 0.003);  // rad/s at the start
  Vec3 acc_bias = Vec3(0.05, -0.04, 0.06);      // m/s^2 at the start
  double stamp_jitter = 1e-4;  // s, stamps off the true sampling instant by U(-j, j)
  bool orientation = true;     // 9-axis output
  double yaw_offset = 0.035;           // rad, initial heading error of the orientation output
  double yaw_drift = 2e-3;             // rad/sqrt(s), random walk of that error
  double tilt_error = 3e-3;            // rad, std of the roll/pitch error (Gauss-Markov)
  double tilt_correlation_time = 10.0; // s
  std::string frame_id = "imu_link";
};

/// Exact (noise-free, bias-free) measurement at time t.
ImuSample idealImu(const TrajectoryModel& trajectory, double t, double gravity);

/// Produces the samples in order at t0, t0 + 1/rate, ...; the noise is a seeded stream, so
/// the same seed gives the same samples.
class ImuSimulator {
 public:
  ImuSimulator(const TrajectoryModel& trajectory, const ImuParams& params, double t0,
               std::uint64_t seed);
  /// True sampling instant of the next sample.
  double nextTime() const { return t0_ + static_cast<double>(index_) / params_.rate; }
  ImuSample next();
  const Vec3& gyroBias() const { return gyro_bias_; }
  const Vec3& accBias() const { return acc_bias_; }

 private:
  const TrajectoryModel* trajectory_;
  ImuParams params_;
  double t0_;
  std::uint64_t index_ = 0;
  CounterRng rng_;
  Vec3 gyro_bias_, acc_bias_;
  double yaw_error_;
  Vec3 tilt_error_ = Vec3::Zero();
};

}  // namespace liosam::sim
