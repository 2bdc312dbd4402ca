#include "liosam/graph/global_graph.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "liosam/core/so3.hpp"
#include "liosam/graph/between_factor.hpp"
#include "liosam/graph/graph_export.hpp"

namespace liosam::graph {
namespace {

Mat3 yawRotation(double yaw) { return Eigen::AngleAxisd(yaw, Vec3::UnitZ()).toRotationMatrix(); }

}  // namespace

GlobalGraphParams globalGraphParamsFrom(const Config& config) {
  GlobalGraphParams params;
  params.gps_enable = config.gps.enable;
  params.loop_enable = config.loop.enable;
  params.graph.use_gps_elevation = config.gps.use_elevation;
  params.gps = gpsConverterParamsFrom(config);
  params.loop = loopClosureParamsFrom(config);
  params.loop_period = config.loop.frequency > 0.0 ? 1.0 / config.loop.frequency : 0.0;
  return params;
}

GlobalGraph::GlobalGraph(const Config& config) : GlobalGraph(globalGraphParamsFrom(config)) {}

GlobalGraph::GlobalGraph(const GlobalGraphParams& params)
    : params_(params),
      graph_(params.graph),
      gps_(params.gps),
      loops_(params.loop),
      alignment_information_(params.graph.use_gps_elevation) {}

void GlobalGraph::addGps(const GpsFix& fix) {
  if (params_.gps_enable) gps_.add(fix);
}

void GlobalGraph::addKeyframe(const std::vector<odometry::Keyframe>& keyframes, std::size_t index) {
  const odometry::Keyframe& kf = keyframes[index];
  if (kf.id != static_cast<int>(index)) {
    throw std::invalid_argument(fmt::format(
        "GlobalGraph: keyframe at position {} has id {} (t={:.3f}); ids must be 0, 1, 2, ...",
        index, kf.id, kf.t));
  }
  if (!kf.T_world_imu.matrix().allFinite()) {
    throw std::invalid_argument(fmt::format("GlobalGraph: keyframe {} (t={:.3f}) has a non-finite pose",
                                            kf.id, kf.t));
  }
  if (index == 0) {
    graph_.addNode(kf.T_world_imu);
    covariance_.addFirst();
    path_.push_back(0.0);
  } else {
    const odometry::Keyframe& prev = keyframes[index - 1];
    const Pose T_rel = prev.T_world_imu.inverse() * kf.T_world_imu;
    const Pose T_imu_lidar = kf.T_world_imu.inverse() * kf.T_world_lidar;
    const Matrix6d information =
        params_.odometry_information_scale *
        clampInformation(relativeInformation(kf.information, prev.T_world_imu, kf.T_world_lidar, T_imu_lidar),
                         params_.odometry_bounds);
    const int from = static_cast<int>(index) - 1;
    const Pose T_from = graph_.pose(from);
    const int node = graph_.addNode(T_from * T_rel);
    graph_.addOdometry(from, node, T_rel, information);
    covariance_.addFromOdometry(from, T_from, T_rel, information);
    path_.push_back(path_.back() + T_rel.translation().norm());
  }
  graph_.addTilt(static_cast<int>(index), kf.T_world_imu.linear().transpose() * Vec3::UnitZ(),
                 params_.tilt_sigma);
  if (params_.loop_enable) loops_.addKeyframe(kf);
  times_.push_back(kf.t);
  const Pose placed = graph_.pose(static_cast<int>(index));
  poses_.push_back(placed);
  reported_poses_.push_back(placed);
  ++counters_.keyframes;
}

void GlobalGraph::addGpsFactor(int node, const LocalFix& fix) {
  graph_.addGps(node, fix.p_enu, fix.covariance);
  const GpsAlignment alignment = graph_.gpsAlignment();
  const Mat3 R = yawRotation(alignment.yaw);
  // The solve's Huber kernel weighs a factor whose whitened residual r exceeds its scale k by
  // k / r: the tracker takes the fix with the covariance the solve effectively gives it, or
  // it would believe the estimate moved onto a far fix that only nudged it.
  const int rows = params_.graph.use_gps_elevation ? 3 : 2;
  const Vec3 residual =
      fix.p_enu - R.transpose() * (poses_[static_cast<std::size_t>(node)].translation() - alignment.translation);
  const double r = std::sqrt(mahalanobis2(residual, fix.covariance, rows));
  const double down_weight = std::max(1.0, r / params_.graph.gps_huber);
  covariance_.gpsUpdate(node, down_weight * R * fix.covariance * R.transpose(), rows);
  gps_.countAdded();
  last_gps_enu_ = fix.p_enu;
  last_gps_time_ = fix.t;
  if (!last_gps_node_ || node > *last_gps_node_) last_gps_node_ = node;
  alignment_information_.add(fix.p_enu, fix.covariance);
}

LocalFix GlobalGraph::correlated(const LocalFix& fix) const {
  LocalFix out = fix;
  if (last_gps_time_) {
    out.covariance *= correlationInflation(fix.t - *last_gps_time_, params_.gps.correlation_time);
  }
  return out;
}

Vec3 GlobalGraph::positionAt(double t, double* extrapolated) const {
  *extrapolated = 0.0;
  const std::size_t n = times_.size();
  if (n == 1) return poses_[0].translation();
  // The segment [k-1, k] holding t, or the first / last segment outside the keyframes.
  const auto it = std::upper_bound(times_.begin(), times_.end(), t);
  const std::size_t k = std::clamp<std::size_t>(static_cast<std::size_t>(it - times_.begin()), 1, n - 1);
  const double t0 = times_[k - 1], t1 = times_[k];
  const Vec3 p0 = poses_[k - 1].translation(), p1 = poses_[k].translation();
  if (t > t1) *extrapolated = t - t1;
  if (t < t0) *extrapolated = t0 - t;
  if (t1 <= t0) return p1;
  return p0 + (p1 - p0) * ((t - t0) / (t1 - t0));
}

std::optional<Vec3> GlobalGraph::gateRejection(int node, const LocalFix& fix) const {
  const auto fixes = gps_.around(fix.t);
  if (!fixes) return std::nullopt;
  const GpsAlignment alignment = graph_.gpsAlignment();
  const Mat3 Rt = yawRotation(alignment.yaw).transpose();
  const Mat3 estimate = Rt * covariance_.positionCovariance(node) * Rt.transpose();
  const double path_since_gps =
      last_gps_node_ ? std::abs(path_[static_cast<std::size_t>(node)] -
                                path_[static_cast<std::size_t>(*last_gps_node_)])
                     : path_[static_cast<std::size_t>(node)];
  const int rows = params_.graph.use_gps_elevation ? 3 : 2;
  const double bound = rows == 3 ? params_.gps_gate.chi2_3d : params_.gps_gate.chi2_2d;
  bool rejected = false;
  for (const LocalFix& raw : {fixes->first, fixes->second}) {
    double extrapolated = 0.0;
    const Vec3 predicted = Rt * (positionAt(raw.t, &extrapolated) - alignment.translation);
    const Mat3 S = raw.covariance + estimate +
                   gateAllowance(params_.gps_gate, path_since_gps, extrapolated) +
                   alignment_information_.predictionCovariance(predicted);
    rejected = rejected || mahalanobis2(raw.p_enu - predicted, S, rows) > bound;
  }
  if (!rejected) return std::nullopt;
  const Vec3 at_node = poses_[static_cast<std::size_t>(node)].translation();
  return Vec3(fix.p_enu - Rt * (at_node - alignment.translation));
}

bool GlobalGraph::tryAlignment() {
  if (gps_pending_.size() < 2) return false;
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  for (const auto& [node, fix] : gps_pending_) centroid += fix.p_enu.head<2>();
  centroid /= static_cast<double>(gps_pending_.size());
  double spread = 0.0;
  for (const auto& [node, fix] : gps_pending_)
    spread = std::max(spread, (fix.p_enu.head<2>() - centroid).norm());
  if (spread < params_.gps_alignment_spread) return false;
  std::vector<Vec3> enu, map;
  for (const auto& [node, fix] : gps_pending_) {
    enu.push_back(fix.p_enu);
    map.push_back(graph_.pose(node).translation());
  }
  const GpsAlignment alignment = alignGps(enu, map, params_.graph.use_gps_elevation);
  graph_.initializeGpsAlignment(alignment);
  spdlog::info("GPS: ENU frame aligned to the map from {} fixes (yaw {:.2f} deg)",
               gps_pending_.size(), alignment.yaw * 180.0 / M_PI);
  for (const auto& [node, fix] : gps_pending_) addGpsFactor(node, correlated(fix));
  gps_pending_.clear();
  return true;
}

bool GlobalGraph::processGps(double stream_time) {
  bool added = false;
  while (gps_next_ < times_.size()) {
    const double t = times_[gps_next_];
    // Wait for a fix after the keyframe, unless the stream is already past any use of it.
    if (gps_.newestTime() < t && stream_time <= t + params_.gps.max_time_gap) break;
    const int node = static_cast<int>(gps_next_++);
    GpsRejection reason{};
    const std::optional<LocalFix> fix = gps_.interpolate(t, &reason);
    if (!fix) {
      gps_.count(reason);
      continue;
    }
    if (!graph_.hasGpsAlignment()) {
      // Before the alignment the estimate has no position in the ENU frame at all: every
      // fix is needed, only the spacing applies.
      if (!gps_pending_.empty() &&
          (fix->p_enu - gps_pending_.back().second.p_enu).head<2>().norm() < params_.gps.min_spacing) {
        gps_.count(GpsRejection::Spacing);
        continue;
      }
      gps_pending_.emplace_back(node, *fix);
      added = tryAlignment() || added;
      continue;
    }
    const Mat3 R = yawRotation(graph_.gpsAlignment().yaw);
    const Mat3 estimate_enu = R.transpose() * covariance_.positionCovariance(node) * R;
    const LocalFix weighted = correlated(*fix);
    if (const auto rejection = gpsFactorGate(weighted, estimate_enu, last_gps_enu_, params_.gps)) {
      gps_.count(*rejection);
      continue;
    }
    if (params_.gps_gate.enable) {
      const std::optional<Vec3> innovation = gateRejection(node, *fix);
      const int rows = params_.graph.use_gps_elevation ? 3 : 2;
      const bool was_open = gate_streak_.open();
      if (!innovation) {
        gate_streak_.reset();
      } else if (!gate_streak_.reject(*innovation, fix->covariance, t,
                                      path_[static_cast<std::size_t>(node)], params_.gps_gate, rows)) {
        gps_.count(GpsRejection::Innovation);
        continue;
      } else if (!was_open) {
        spdlog::info("GPS: fixes up to t={:.3f} disagreed with the estimate consistently over >= {:.0f} m "
                     "and {:.0f} s (now by {:.1f} m): taken, the estimate drifted",
                     t, params_.gps_gate.reopen_distance, params_.gps_gate.reopen_time,
                     innovation->head(rows).norm());
      }
    }
    addGpsFactor(node, weighted);
    added = true;
  }
  // Keyframes to come are no older than the first untried one (or the newest).
  const double next = gps_next_ < times_.size() ? times_[gps_next_] : times_.back();
  gps_.pruneBefore(next - params_.gps.max_time_gap);
  return added;
}

bool GlobalGraph::processLoops(const std::vector<odometry::Keyframe>& keyframes) {
  const double t = times_.back();
  if (last_loop_search_ && t < *last_loop_search_ + params_.loop_period) return false;
  last_loop_search_ = t;
  const int query = size() - 1;
  const std::optional<LoopConstraint> loop = loops_.detect(query, keyframes, poses_, path_);
  if (!loop) return false;
  graph_.addLoop(loop->match, loop->query, loop->T_match_query, loop->information);
  covariance_.loopUpdate(loop->match, loop->query, poses_[static_cast<std::size_t>(loop->match)],
                         loop->T_match_query, loop->information);
  spdlog::debug("loop {} -> {} ({}, fitness {:.3f} m, {} matches)", loop->match, loop->query,
                loop->source == LoopSource::Distance ? "distance" : "scan context", loop->fitness,
                loop->correspondences);
  // One new factor moves the solution by no more than its own error at the estimate: below
  // the correction thresholds no keyframe would be corrected, so the factor waits in the
  // graph for the next solve. On repeated laps nearly every loop agrees (a 45-minute drive:
  // 2380 loops, each a full re-solve of up to 21,000 keyframes, held the run at 1x real time).
  const Vector6d e = BetweenFactor::error(loop->T_match_query,
                                          poses_[static_cast<std::size_t>(loop->match)],
                                          poses_[static_cast<std::size_t>(loop->query)]);
  if (e.head<3>().norm() < params_.correction_translation &&
      e.tail<3>().norm() < params_.correction_rotation) {
    ++counters_.loops_agreeing;
    unsolved_loops_ = true;
    return false;
  }
  return true;
}

bool GlobalGraph::update(const std::vector<odometry::Keyframe>& keyframes) {
  if (keyframes.size() < poses_.size()) {
    throw std::invalid_argument(fmt::format("GlobalGraph: {} keyframes given, {} already in the graph",
                                            keyframes.size(), poses_.size()));
  }
  for (std::size_t i = poses_.size(); i < keyframes.size(); ++i) addKeyframe(keyframes, i);
  if (poses_.empty()) return false;
  const double stream_time = std::max(times_.back(), gps_.newestTime());
  bool solve = false;
  if (params_.gps_enable) solve = processGps(stream_time) || solve;
  if (params_.loop_enable) solve = processLoops(keyframes) || solve;
  if (!solve) return false;
  return solveAndReport();
}

bool GlobalGraph::solvePending() {
  if (!unsolved_loops_) return false;
  return solveAndReport();
}

bool GlobalGraph::solveAndReport() {
  const SolveReport report = graph_.optimize();
  unsolved_loops_ = false;
  ++counters_.solves;
  if (!report.usable) {
    spdlog::warn("graph: solve failed at t={:.3f}; keeping the previous estimate", times_.back());
    return false;
  }
  poses_ = graph_.poses();
  bool moved = false;
  for (std::size_t i = 0; i < poses_.size() && !moved; ++i) {
    const Pose d = reported_poses_[i].inverse() * poses_[i];
    moved = d.translation().norm() > params_.correction_translation ||
            so3::log(Mat3(d.linear())).norm() > params_.correction_rotation;
  }
  if (!moved) return false;
  reported_poses_ = poses_;
  ++counters_.corrections;
  return true;
}

GraphCounters GlobalGraph::counters() const {
  GraphCounters c = counters_;
  c.gps = gps_.counters();
  c.gps_pending = gps_pending_.size();
  c.loops = loops_.counters();
  return c;
}

std::optional<GpsAlignment> GlobalGraph::gpsAlignment() const {
  if (!graph_.hasGpsAlignment()) return std::nullopt;
  return graph_.gpsAlignment();
}

PoseGraphExport GlobalGraph::exportGraph() const { return exportPoseGraph(graph_); }

}  // namespace liosam::graph
