#pragma once
// GNSS fixes of the IMU position: NavSatFix-style geodetic fixes around a WGS84 origin (the
// world frame is the ENU frame at that origin), with time-correlated plus white error,
// vertical error several times the horizontal, the matching covariance, and outage windows
// in which no fix is produced.
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <GeographicLib/LocalCartesian.hpp>

#include "liosam/core/types.hpp"
#include "liosam/sim/random.hpp"
#include "liosam/sim/trajectory_model.hpp"

namespace liosam::sim {

struct GpsParams {
  double rate = 2.0;               // Hz
  double sigma_horizontal = 1.0;   // m, per axis
  double sigma_vertical = 3.0;     // m
  double correlation_time = 30.0;  // s; 80 % of the error variance is this slow
  Vec3 origin_lla = Vec3(42.3601, -71.0942, 10.0);  // deg, deg, m (world origin)
  std::vector<std::pair<double, double>> outages;   // absolute [from, to) without fixes
  std::string frame_id = "gps";
};

bool inOutage(const GpsParams& params, double t);

/// World (ENU) position -> (lat, lon, alt) around the origin, and back.
Vec3 worldToGeodetic(const GpsParams& params, const Vec3& p_world);
Vec3 geodeticToWorld(const GpsParams& params, const Vec3& lla);

class GpsSimulator {
 public:
  GpsSimulator(const TrajectoryModel& trajectory, const GpsParams& params, double t0,
               std::uint64_t seed);
  double nextTime() const { return t0_ + static_cast<double>(index_) / params_.rate; }
  /// The fix at nextTime(), or nullopt inside an outage; advances either way.
  std::optional<GpsFix> next();

 private:
  const TrajectoryModel* trajectory_;
  GpsParams params_;
  GeographicLib::LocalCartesian enu_;
  double t0_;
  std::uint64_t index_ = 0;
  CounterRng rng_;
  Vec3 slow_error_;  // Gauss-Markov part, in units of sigma
};

}  // namespace liosam::sim
