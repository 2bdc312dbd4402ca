#include "liosam/eval/evaluate.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "liosam/eval/association.hpp"

namespace liosam::eval {
namespace {

constexpr double kRadToDeg = 57.29577951308232;

// Rotation angle in degrees (via the quaternion: acos of the trace loses precision near 0).
double angleDeg(const Mat3& R) {
  const Quat q = Quat(R).normalized();
  return 2.0 * std::atan2(q.vec().norm(), std::abs(q.w())) * kRadToDeg;
}

Pose relativeError(const Pose& gi, const Pose& gj, const Pose& ei, const Pose& ej) {
  return (gi.inverse() * gj).inverse() * (ei.inverse() * ej);
}

}  // namespace

ErrorStats errorStats(std::vector<double> v) {
  ErrorStats s;
  s.count = v.size();
  if (v.empty()) return s;
  double sum = 0.0, sq = 0.0;
  for (double x : v) {
    sum += x;
    sq += x * x;
    s.max = std::max(s.max, x);
  }
  const double n = static_cast<double>(v.size());
  s.mean = sum / n;
  s.rmse = std::sqrt(sq / n);
  s.std = std::sqrt(std::max(sq / n - s.mean * s.mean, 0.0));
  std::sort(v.begin(), v.end());
  s.median = v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
  return s;
}

Result evaluate(const Trajectory& gt, const Trajectory& est, const Options& opt) {
  const std::vector<PosePair> pairs = associate(gt, est, opt.max_gap);
  if (pairs.size() < 2)
    throw std::invalid_argument("evaluate: only " + std::to_string(pairs.size()) +
                                " estimated poses fall within the ground truth's time span");
  Result r;
  r.gt_poses = gt.size();
  r.est_poses = est.size();
  r.matched = pairs.size();
  r.alignment = opt.alignment;
  r.rpe_delta = opt.rpe_delta;
  r.duration = pairs.back().t - pairs.front().t;
  const std::size_t n = pairs.size();

  // Alignment of the estimate onto GT.
  if (opt.alignment != Alignment::None) {
    std::vector<Vec3> pe(n), pg(n);
    for (std::size_t i = 0; i < n; ++i) {
      pe[i] = pairs[i].est.translation();
      pg[i] = pairs[i].gt.translation();
    }
    r.align = opt.alignment == Alignment::Yaw ? alignYaw(pe, pg)
                                              : umeyama(pe, pg, opt.alignment == Alignment::Sim3);
  }
  std::vector<Pose> E(n), G(n);
  std::vector<double> dist(n, 0.0), ate_t(n), ate_r(n);
  r.times.resize(n);
  r.gt_positions.resize(n);
  r.est_positions.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    G[i] = pairs[i].gt;
    E[i] = r.align.apply(pairs[i].est);
    if (i > 0) dist[i] = dist[i - 1] + (G[i].translation() - G[i - 1].translation()).norm();
    ate_t[i] = (G[i].translation() - E[i].translation()).norm();
    ate_r[i] = angleDeg(G[i].linear().transpose() * E[i].linear());
    r.times[i] = pairs[i].t;
    r.gt_positions[i] = G[i].translation();
    r.est_positions[i] = E[i].translation();
  }
  r.errors = ate_t;
  r.path_length = dist.back();
  r.ate_translation = errorStats(ate_t);
  r.ate_rotation = errorStats(ate_r);

  // KITTI-style segments; starts every segment_start_spacing metres of path.
  std::vector<std::size_t> starts;
  for (std::size_t i = 0; i < n; ++i)
    if (starts.empty() || dist[i] - dist[starts.back()] >= opt.segment_start_spacing)
      starts.push_back(i);
  double sum_t = 0.0, sum_r = 0.0;
  std::size_t count_all = 0;
  for (double L : opt.segment_lengths) {
    if (!(L > 0.0) || L > r.path_length) continue;
    SegmentError seg;
    seg.length = L;
    std::size_t j = 0;
    for (std::size_t i : starts) {
      j = std::max(j, i);
      while (j < n && dist[j] - dist[i] < L) ++j;
      if (j >= n) break;
      const Pose err = relativeError(G[i], G[j], E[i], E[j]);
      seg.translation_percent += err.translation().norm() / L * 100.0;
      seg.rotation_deg_per_m += angleDeg(err.linear()) / L;
      ++seg.count;
    }
    if (seg.count == 0) continue;
    sum_t += seg.translation_percent;
    sum_r += seg.rotation_deg_per_m;
    count_all += seg.count;
    seg.translation_percent /= static_cast<double>(seg.count);
    seg.rotation_deg_per_m /= static_cast<double>(seg.count);
    r.segments.push_back(seg);
  }
  if (count_all > 0) {
    r.rpe_translation_percent = sum_t / static_cast<double>(count_all);
    r.rpe_rotation_deg_per_m = sum_r / static_cast<double>(count_all);
  }

  // RPE over a fixed time step: pair i with the first pose at least rpe_delta later (skipped
  // when that is more than 1.5 rpe_delta later: a gap in the estimate).
  std::vector<double> rt, rr;
  std::size_t j = 0;
  for (std::size_t i = 0; i < n; ++i) {
    j = std::max(j, i + 1);
    while (j < n && pairs[j].t - pairs[i].t < opt.rpe_delta - 1e-9) ++j;
    if (j >= n) break;
    if (pairs[j].t - pairs[i].t > 1.5 * opt.rpe_delta) continue;
    const Pose err = relativeError(G[i], G[j], E[i], E[j]);
    rt.push_back(err.translation().norm());
    rr.push_back(angleDeg(err.linear()));
  }
  r.rpe_delta_translation = errorStats(rt);
  r.rpe_delta_rotation = errorStats(rr);

  // End-to-end: the raw estimate moved so its first pose is GT's first pose.
  const Pose first = pairs.front().gt * pairs.front().est.inverse();
  r.end_to_end = ((first * pairs.back().est).translation() - pairs.back().gt.translation()).norm();
  r.drift_percent = r.path_length > 0.0 ? 100.0 * r.end_to_end / r.path_length : 0.0;
  return r;
}

}  // namespace liosam::eval
