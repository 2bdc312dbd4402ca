#include "liosam/frontend/ring_time_inference.hpp"

#include <cmath>

#include "liosam/frontend/beam_table.hpp"

namespace liosam::frontend {
namespace {

constexpr double kTwoPi = 2.0 * M_PI;
constexpr std::size_t kTableSamples = 8192;  // points used to derive the beam table
constexpr double kOrderedShare = 0.9;  // |net sweep| / total sweep of a cloud in firing order
constexpr double kStartTolerance = kTwoPi / 36.0;  // a ring may start this much before

bool finite(const LidarPoint& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
}

bool isPrime(std::size_t n) {
  if (n < 2) return false;
  for (std::size_t d = 2; d * d <= n; ++d) {
    if (n % d == 0) return false;
  }
  return true;
}

/// A sampling stride that visits every beam of a cloud in firing order: 1, or a prime that
/// does not divide the beam count.
std::size_t sampleStride(std::size_t n_points, int n_scan) {
  std::size_t stride = n_points / kTableSamples;
  if (stride <= 1) return 1;
  while (!isPrime(stride) || static_cast<std::size_t>(n_scan) % stride == 0) ++stride;
  return stride;
}

double azimuthOf(const LidarPoint& p) { return std::atan2(p.y, p.x); }  // float: ~1e-7 rad

/// Angle in [lo, lo + 2 pi).
double wrapFrom(double a, double lo) { return a - kTwoPi * std::floor((a - lo) / kTwoPi); }

}  // namespace

double wrapAngle(double a) { return -wrapFrom(-a, -M_PI); }

RingInference inferRings(std::vector<LidarPoint>& points, const LidarConfig& lidar) {
  std::vector<double> sample;
  const std::size_t stride = sampleStride(points.size(), lidar.n_scan);
  for (std::size_t i = 0; i < points.size(); i += stride) {
    if (finite(points[i])) sample.push_back(elevationOf(points[i]));
  }
  RingInference result;
  std::optional<BeamTable> table = beamTableFromElevations(std::move(sample), lidar.n_scan);
  result.source = RingInference::Source::ScanData;
  if (table && static_cast<int>(table->elevations.size()) < lidar.n_scan) {
    if (auto known = knownBeamTable(lidar.type, lidar.n_scan)) {
      table = std::move(known);
      result.source = RingInference::Source::SensorTable;
    }
  }
  if (!table) {
    for (auto& p : points) p.ring = -1;
    result.source = RingInference::Source::None;
    return result;
  }
  result.beams = static_cast<int>(table->elevations.size());
  for (auto& p : points) p.ring = finite(p) ? nearestBeam(*table, elevationOf(p)) : -1;
  return result;
}

TimeInference inferTimesFromAzimuth(std::vector<LidarPoint>& points, const LidarConfig& lidar) {
  int n_rings = 0;
  for (const auto& p : points) n_rings = std::max(n_rings, p.ring + 1);

  std::vector<double> azimuth(points.size(), 0.0);
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (finite(points[i])) azimuth[i] = azimuthOf(points[i]);
  }
  // Net and total azimuth sweep along each ring in array order.
  std::vector<double> last(n_rings, 0.0);
  std::vector<char> seen(n_rings, 0);
  double net = 0.0, total = 0.0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const LidarPoint& p = points[i];
    if (p.ring < 0 || !finite(p)) continue;
    const double a = azimuth[i];
    if (seen[p.ring]) {
      const double d = wrapAngle(a - last[p.ring]);
      net += d;
      total += std::abs(d);
    }
    seen[p.ring] = 1;
    last[p.ring] = a;
  }

  TimeInference info;
  info.firing_order = total > 0.0 && std::abs(net) >= kOrderedShare * total;
  info.spin = info.firing_order && net > 0.0 ? 1 : -1;
  info.start_azimuth = M_PI;
  if (info.firing_order) {
    for (std::size_t i = 0; i < points.size(); ++i) {
      if (points[i].ring >= 0 && finite(points[i])) {
        info.start_azimuth = azimuth[i];
        break;
      }
    }
  }

  const double seconds_per_radian = lidar.scan_period / kTwoPi;
  // Unsorted: a point up to half a column before the start azimuth is at the start.
  const double half_column = M_PI / std::max(lidar.horizon_scan, 1);
  std::vector<double> swept(n_rings, 0.0);
  std::fill(seen.begin(), seen.end(), 0);
  for (std::size_t i = 0; i < points.size(); ++i) {
    LidarPoint& p = points[i];
    if (!finite(p)) continue;
    const double a = azimuth[i];
    const double from_start = info.spin * (a - info.start_azimuth);
    double angle;
    if (!info.firing_order || p.ring < 0) {
      angle = wrapFrom(from_start, info.firing_order ? -kStartTolerance : -half_column);
    } else if (!seen[p.ring]) {
      angle = wrapFrom(from_start, -kStartTolerance);
      seen[p.ring] = 1;
    } else {
      angle = swept[p.ring] + info.spin * wrapAngle(a - last[p.ring]);
    }
    if (p.ring >= 0) {
      swept[p.ring] = angle;
      last[p.ring] = a;
    }
    p.time = static_cast<float>(std::max(0.0, angle) * seconds_per_radian);
  }
  return info;
}

void inferTimesFromOrder(std::vector<LidarPoint>& points, double scan_period) {
  const double n = static_cast<double>(std::max<std::size_t>(points.size(), 1));
  for (std::size_t i = 0; i < points.size(); ++i) {
    points[i].time = static_cast<float>(scan_period * static_cast<double>(i) / n);
  }
}

}  // namespace liosam::frontend
