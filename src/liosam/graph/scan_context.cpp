#include "liosam/graph/scan_context.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace liosam::graph {
namespace {
constexpr double kTwoPi = 6.283185307179586;
}

double headingOf(const Mat3& R_world_sensor) {
  const Vec3 x = R_world_sensor.col(0);
  return std::atan2(x.y(), x.x());
}

ScanContext makeScanContext(const registration::PointCloud& cloud_lidar, const Mat3& R_world_lidar,
                            const ScanContextParams& params) {
  ScanContext sc;
  sc.bins = Eigen::MatrixXf::Zero(params.rings, params.sectors);
  // Level frame: world axes rotated by the heading, so only roll and pitch are removed.
  const Mat3 R_level_lidar =
      Eigen::AngleAxisd(-headingOf(R_world_lidar), Vec3::UnitZ()).toRotationMatrix() * R_world_lidar;
  for (const Eigen::Vector3f& pf : cloud_lidar) {
    const Vec3 p = R_level_lidar * pf.cast<double>();
    const double r = std::hypot(p.x(), p.y());
    if (!(r < params.max_radius) || r < 1e-6) continue;
    const int ring = std::min(params.rings - 1, static_cast<int>(r / params.max_radius * params.rings));
    const double azimuth = std::atan2(p.y(), p.x());  // [-pi, pi]
    const int sector = std::min(params.sectors - 1,
                                static_cast<int>((azimuth + M_PI) / kTwoPi * params.sectors));
    const float height = static_cast<float>(std::max(0.0, p.z() + params.height_offset));
    float& bin = sc.bins(ring, sector);
    bin = std::max(bin, height);
  }
  sc.ring_key = sc.bins.rowwise().mean();
  return sc;
}

ScanContextMatch compareScanContexts(const ScanContext& query, const ScanContext& candidate) {
  const int sectors = static_cast<int>(query.bins.cols());
  Eigen::VectorXf q_norm(sectors), c_norm(sectors);
  for (int j = 0; j < sectors; ++j) {
    q_norm(j) = query.bins.col(j).norm();
    c_norm(j) = candidate.bins.col(j).norm();
  }
  ScanContextMatch best;
  for (int shift = 0; shift < sectors; ++shift) {
    double sum = 0.0;
    int shared = 0;
    for (int j = 0; j < sectors; ++j) {
      const int k = (j + shift) % sectors;
      if (q_norm(j) == 0.f || c_norm(k) == 0.f) continue;
      sum += static_cast<double>(query.bins.col(j).dot(candidate.bins.col(k))) /
             (static_cast<double>(q_norm(j)) * c_norm(k));
      ++shared;
    }
    const double d = shared == 0 ? 1.0 : 1.0 - sum / shared;
    if (d < best.distance) {
      best.distance = d;
      best.shift = shift;
    }
  }
  // Query azimuth b shows what the candidate sees at b + shift * step, so the query is
  // turned by +shift * step relative to the candidate.
  double yaw = best.shift * kTwoPi / sectors;
  if (yaw > M_PI) yaw -= kTwoPi;
  best.yaw = yaw;
  return best;
}

void ScanContextDatabase::add(ScanContext descriptor, double t) {
  entries_.push_back(std::move(descriptor));
  times_.push_back(t);
}

std::optional<ScanContextMatch> ScanContextDatabase::query(const ScanContext& descriptor, double t) const {
  std::vector<std::pair<float, int>> keys;  // (squared ring-key distance, index)
  for (int i = 0; i < size(); ++i) {
    if (times_[static_cast<std::size_t>(i)] > t - params_.exclude_recent) continue;
    keys.emplace_back((entries_[static_cast<std::size_t>(i)].ring_key - descriptor.ring_key).squaredNorm(), i);
  }
  const std::size_t n = std::min(keys.size(), static_cast<std::size_t>(params_.candidates));
  std::partial_sort(keys.begin(), keys.begin() + static_cast<std::ptrdiff_t>(n), keys.end());
  std::optional<ScanContextMatch> best;
  for (std::size_t k = 0; k < n; ++k) {
    ScanContextMatch m = compareScanContexts(descriptor, entries_[static_cast<std::size_t>(keys[k].second)]);
    m.index = keys[k].second;
    if (m.distance < params_.distance_threshold && (!best || m.distance < best->distance)) best = m;
  }
  return best;
}

}  // namespace liosam::graph
