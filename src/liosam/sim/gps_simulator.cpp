#include "liosam/sim/gps_simulator.hpp"

#include <cmath>

namespace liosam::sim {
namespace {
constexpr double kSlowShare = 0.8;  // of the variance
}

bool inOutage(const GpsParams& params, double t) {
  for (const auto& [from, to] : params.outages)
    if (t >= from && t < to) return true;
  return false;
}

Vec3 worldToGeodetic(const GpsParams& params, const Vec3& p) {
  const GeographicLib::LocalCartesian enu(params.origin_lla.x(), params.origin_lla.y(),
                                          params.origin_lla.z());
  Vec3 lla;
  enu.Reverse(p.x(), p.y(), p.z(), lla.x(), lla.y(), lla.z());
  return lla;
}

Vec3 geodeticToWorld(const GpsParams& params, const Vec3& lla) {
  const GeographicLib::LocalCartesian enu(params.origin_lla.x(), params.origin_lla.y(),
                                          params.origin_lla.z());
  Vec3 p;
  enu.Forward(lla.x(), lla.y(), lla.z(), p.x(), p.y(), p.z());
  return p;
}

GpsSimulator::GpsSimulator(const TrajectoryModel& trajectory, const GpsParams& params, double t0,
                           std::uint64_t seed)
    : trajectory_(&trajectory),
      params_(params),
      enu_(params.origin_lla.x(), params.origin_lla.y(), params.origin_lla.z()),
      t0_(t0),
      rng_(hashKey(seed, 0x6b5)) {
  slow_error_ = rng_.gaussian3();
}

std::optional<GpsFix> GpsSimulator::next() {
  const double t = nextTime();
  ++index_;
  // The slow error evolves whether or not a fix is produced.
  const double a = std::exp(-1.0 / (params_.rate * params_.correlation_time));
  const Vec3 w = rng_.gaussian3();
  slow_error_ = a * slow_error_ + std::sqrt(1.0 - a * a) * w;
  const Vec3 white = rng_.gaussian3();
  if (inOutage(params_, t)) return std::nullopt;
  const Vec3 sigma(params_.sigma_horizontal, params_.sigma_horizontal, params_.sigma_vertical);
  const Vec3 unit = std::sqrt(kSlowShare) * slow_error_ + std::sqrt(1.0 - kSlowShare) * white;
  const Vec3 p = trajectory_->position(t) + sigma.cwiseProduct(unit);
  GpsFix fix;
  fix.t = t;
  fix.kind = GpsFix::Kind::Geodetic;
  fix.status = GpsFix::Status::Fix;
  enu_.Reverse(p.x(), p.y(), p.z(), fix.value.x(), fix.value.y(), fix.value.z());
  fix.covariance = sigma.cwiseAbs2().asDiagonal();
  return fix;
}

}  // namespace liosam::sim
