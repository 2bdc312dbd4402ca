#include "liosam/frontend/front_end.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

#include "liosam/frontend/neighbourhood_features.hpp"
#include "liosam/frontend/ring_time_inference.hpp"

namespace liosam::frontend {
namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

constexpr int kMaxRings = 1024;
constexpr double kMaxShareBeyondNScan = 0.01;
constexpr int kMaxColumns = 65536;

void checkLidarConfig(const LidarConfig& lidar, double stamp) {
  const auto fail = [&](const std::string& what) {
    throw std::invalid_argument("front end, scan at t=" + std::to_string(stamp) + ": " + what);
  };
  if (lidar.n_scan < 1 || lidar.n_scan > kMaxRings) fail("N_SCAN must be in [1, 1024]");
  if (lidar.horizon_scan < 1 || lidar.horizon_scan > kMaxColumns) {
    fail("Horizon_SCAN must be in [1, 65536]");
  }
  if (lidar.downsample_rate < 1) fail("downsampleRate must be >= 1");
  if (!(lidar.scan_period > 0.0)) fail("scan period must be > 0");
  if (!(lidar.min_range >= 0.0 && lidar.max_range > lidar.min_range)) {
    fail("need 0 <= lidarMinRange < lidarMaxRange");
  }
}

double sweepEnd(const LidarScan& scan, double scan_period) {
  if (!scan.has_time) return scan.stamp + scan_period;
  double last = 0.0;
  for (const auto& p : scan.points)
    if (std::isfinite(p.time) && p.time > last && p.time < 2.0 * scan_period) last = p.time;
  return scan.stamp + last;
}

std::vector<ProjectedPoint> pointsInRange(const std::vector<LidarPoint>& points,
                                          const LidarConfig& lidar, FrontEndStats* stats) {
  std::vector<ProjectedPoint> kept;
  kept.reserve(points.size());
  for (const LidarPoint& p : points) {
    const Eigen::Vector3f xyz(p.x, p.y, p.z);
    if (!xyz.allFinite() || !usableTime(p.time, lidar.scan_period)) {
      ++stats->invalid_points;
      continue;
    }
    const double range = xyz.cast<double>().norm();
    if (range < lidar.min_range || range > lidar.max_range) {
      ++stats->out_of_range;
      continue;
    }
    kept.push_back({xyz, static_cast<float>(range), p.time, 0});
  }
  return kept;
}

std::optional<ScanMotion> chooseMotion(const Trajectory& imu_poses, const Pose& T_imu_lidar,
                                       const std::optional<ConstantVelocity>& fallback,
                                       double stamp, double first, double last,
                                       DeskewSource* source) {
  if (auto motion = motionFromTrajectory(imu_poses, T_imu_lidar, stamp, first, last,
                                         kMaxTrajectoryExtrapolation)) {
    *source = DeskewSource::ImuTrajectory;
    return motion;
  }
  if (fallback) {
    *source = DeskewSource::ConstantVelocity;
    return motionFromConstantVelocity(*fallback, T_imu_lidar, first, last);
  }
  *source = DeskewSource::None;
  return std::nullopt;
}

}  // namespace

PreparedScan prepareScan(const LidarScan& scan, const Config& config) {
  const LidarConfig& lidar = config.lidar;
  checkLidarConfig(lidar, scan.stamp);
  const auto prepare_start = Clock::now();
  PreparedScan prepared;
  prepared.stamp = scan.stamp;
  prepared.sweep_end = sweepEnd(scan, lidar.scan_period);
  FrontEndStats& stats = prepared.stats;
  stats.input_points = scan.points.size();

  // Inference writes into a copy; complete clouds are used in place.
  auto start = Clock::now();
  const bool has_time =
      scan.has_time && std::any_of(scan.points.begin(), scan.points.end(), [&](const LidarPoint& p) {
        return usableTime(p.time, lidar.scan_period);
      });
  const bool livox = lidar.type == LidarType::Livox;
  std::vector<LidarPoint> inferred;
  if ((!livox && !scan.has_ring) || !has_time) inferred = scan.points;
  const std::vector<LidarPoint>& points = inferred.empty() ? scan.points : inferred;
  stats.ring_free_features = livox;
  if (!livox && !scan.has_ring) {
    stats.rings_inferred = true;
    stats.ring_free_features = inferRings(inferred, lidar).source == RingInference::Source::None;
  }
  if (!has_time) {
    stats.times_inferred = true;
    if (stats.ring_free_features) {
      inferTimesFromOrder(inferred, lidar.scan_period);
    } else {
      stats.firing_order = inferTimesFromAzimuth(inferred, lidar).firing_order;
    }
  }
  stats.inference_ms = msSince(start);

  start = Clock::now();
  ProjectedScan& projected = prepared.projected;
  if (stats.ring_free_features) {
    projected.points = pointsInRange(points, lidar, &stats);
  } else {
    ProjectionCounts counts;
    projected = projectToRangeImage(points, lidar, &counts);
    // A stray ring number is a bad point; many of them are a configuration error (LIO-SAM
    // silently keeps only the first N_SCAN rings, which leaves too few features to track).
    if (static_cast<double>(counts.ring_beyond_n_scan) > kMaxShareBeyondNScan * points.size()) {
      throw std::invalid_argument(fmt::format(
          "front end, scan at t={:.6f}: {} of {} points have a ring >= N_SCAN ({}; highest ring {}): "
          "set N_SCAN to the lidar's number of beams",
          scan.stamp, counts.ring_beyond_n_scan, points.size(), lidar.n_scan, counts.highest_ring));
    }
    stats.invalid_points += counts.invalid;
    stats.out_of_range += counts.out_of_range;
    stats.skipped_ring += counts.skipped_ring;
    stats.cell_conflicts += counts.cell_conflicts;
  }
  stats.kept_points = projected.points.size();
  stats.projection_ms = msSince(start);

  // Ring features are chosen from ranges and columns alone; neighbourhood features need the
  // de-skewed cloud (completeScan).
  if (!stats.ring_free_features && !projected.points.empty()) {
    start = Clock::now();
    prepared.ring_features = chooseRingFeatures(projected, config.features);
    stats.features_ms = msSince(start);
  }
  prepared.prepare_ms = msSince(prepare_start);
  return prepared;
}

FrontEndResult completeScan(const PreparedScan& prepared, const Trajectory& imu_poses,
                            const Pose& T_imu_lidar, const Config& config,
                            const std::optional<ConstantVelocity>& fallback) {
  if (!T_imu_lidar.matrix().allFinite()) {
    throw std::invalid_argument("front end, scan at t=" + std::to_string(prepared.stamp) +
                                ": the IMU-lidar extrinsic is not finite");
  }
  FrontEndResult result;
  FrontEndStats& stats = result.stats;
  stats = prepared.stats;
  const double stamp = prepared.stamp;
  const std::vector<ProjectedPoint>& points = prepared.projected.points;
  result.scan_start_time = result.scan_end_time = stamp;
  if (points.empty()) return result;

  auto start = Clock::now();
  const auto [first, last] = std::minmax_element(
      points.begin(), points.end(),
      [](const ProjectedPoint& a, const ProjectedPoint& b) { return a.time < b.time; });
  const double t_first = first->time;
  const double t_last = last->time;
  result.scan_start_time = stamp + t_first;
  result.scan_end_time = stamp + t_last;
  const std::optional<ScanMotion> motion =
      chooseMotion(imu_poses, T_imu_lidar, fallback, stamp, t_first, t_last, &stats.deskew);
  PointCloud& cloud = result.features.cloud;
  if (motion) {
    cloud = deskewToScanEnd(*motion, points);
  } else {
    cloud.reserve(points.size());
    for (const auto& p : points) cloud.push_back(p.xyz);
  }
  stats.deskew_ms = msSince(start);

  start = Clock::now();
  FeatureSet features = prepared.ring_features
                            ? gatherRingFeatures(*prepared.ring_features, cloud, config.features)
                            : extractNeighbourhoodFeatures(cloud, config.features);
  result.features.edges = std::move(features.edges);
  result.features.planes = std::move(features.planes);
  stats.unreliable_points = features.unreliable;
  stats.plane_candidates = features.plane_candidates;
  stats.edges = result.features.edges.size();
  stats.planes = result.features.planes.size();
  stats.features_ms += msSince(start);
  return result;
}

FrontEndResult processScan(const LidarScan& scan, const Trajectory& imu_poses,
                           const Pose& T_imu_lidar, const Config& config,
                           const std::optional<ConstantVelocity>& fallback) {
  return completeScan(prepareScan(scan, config), imu_poses, T_imu_lidar, config, fallback);
}

}  // namespace liosam::frontend
