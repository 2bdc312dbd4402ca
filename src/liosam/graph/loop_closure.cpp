#include "liosam/graph/loop_closure.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>
#include <fmt/format.h>

#include "liosam/core/so3.hpp"

namespace liosam::graph {
namespace {

Pose imuToLidar(const odometry::Keyframe& kf) { return kf.T_world_imu.inverse() * kf.T_world_lidar; }

double rotationAngle(const Mat3& R) { return so3::log(R).norm(); }

/// Smallest eigenvalue of the translation block of the normal matrix whose eigen
/// decomposition `d` holds, divided by the number of correspondences.
double weakestTranslationPerCorrespondence(const registration::Degeneracy& d, int correspondences) {
  if (correspondences <= 0) return 0.0;
  const Matrix6d H = d.eigenvectors * d.eigenvalues.asDiagonal() * d.eigenvectors.transpose();
  const Eigen::SelfAdjointEigenSolver<Mat3> solver(Mat3(H.topLeftCorner<3, 3>()));
  return solver.eigenvalues()(0) / correspondences;
}

}  // namespace

LoopClosureParams loopClosureParamsFrom(const Config& config) {
  LoopClosureParams params;
  params.search_radius = config.loop.search_radius;
  params.time_diff = config.loop.time_diff;
  params.search_num = config.loop.search_num;
  params.scan_context = config.loop.scan_context;
  params.scan_context_params.exclude_recent = config.loop.time_diff;
  params.max_fitness = config.loop.fitness_score / 3.0;
  params.matcher = registration::matcherParamsFrom(config);
  params.map = registration::localMapParamsFrom(config);
  return params;
}

const char* toString(LoopRejection reason) {
  switch (reason) {
    case LoopRejection::NotConverged: return "not converged";
    case LoopRejection::Correspondences: return "too few correspondences";
    case LoopRejection::Fitness: return "fitness";
    case LoopRejection::WeakTranslation: return "translation not measured";
    case LoopRejection::Inconsistent: return "inconsistent from a perturbed guess";
    case LoopRejection::Implausible: return "implausible correction";
    case LoopRejection::Count: break;
  }
  return "?";
}

std::size_t LoopCounters::rejectedTotal() const {
  std::size_t total = 0;
  for (std::size_t n : rejected) total += n;
  return total;
}

std::string LoopCounters::summary() const {
  std::string details;
  for (std::size_t i = 0; i < rejected.size(); ++i) {
    if (rejected[i] == 0) continue;
    if (!details.empty()) details += ", ";
    details += fmt::format("{} {}", toString(static_cast<LoopRejection>(i)), rejected[i]);
  }
  return fmt::format("candidates {} (distance {}, scan context {}), added {}, rejected {}{}",
                     candidates(), distance_candidates, scan_context_candidates, accepted,
                     rejectedTotal(), details.empty() ? "" : " (" + details + ")");
}

LoopDetector::LoopDetector(const LoopClosureParams& params)
    : params_(params), scan_contexts_(params.scan_context_params) {
  params_.matcher.degeneracy_threshold = 0.0;
  params_.map.search_radius = std::max(params_.map.search_radius, params_.coarse_radius);
}

void LoopDetector::addKeyframe(const odometry::Keyframe& keyframe) {
  if (!params_.scan_context) return;
  scan_contexts_.add(makeScanContext(keyframe.cloud, keyframe.T_world_lidar.linear(),
                                     params_.scan_context_params),
                     keyframe.t);
}

std::vector<LoopCandidate> LoopDetector::findCandidates(int query,
                                                        const std::vector<odometry::Keyframe>& keyframes,
                                                        const std::vector<Pose>& poses) const {
  std::vector<LoopCandidate> out;
  const odometry::Keyframe& q = keyframes.at(static_cast<std::size_t>(query));
  const Pose T_il = imuToLidar(q);
  const Vec3 p = poses.at(static_cast<std::size_t>(query)).translation();
  int nearest = -1;
  double best = params_.search_radius;
  for (int i = 0; i < query; ++i) {
    if (keyframes[static_cast<std::size_t>(i)].t > q.t - params_.time_diff) break;
    const double d = (poses[static_cast<std::size_t>(i)].translation() - p).norm();
    if (d <= best) {  // ties: the newer one
      best = d;
      nearest = i;
    }
  }
  if (nearest >= 0) {
    out.push_back({LoopSource::Distance, query, nearest, poses[static_cast<std::size_t>(query)] * T_il});
  }
  if (!params_.scan_context || query >= scan_contexts_.size()) return out;
  const std::optional<ScanContextMatch> m = scan_contexts_.query(scan_contexts_.at(query), q.t);
  if (!m || m->index == nearest) return out;
  // The query at the match's position, turned from the match's heading by the SC yaw, with
  // its own estimated roll and pitch.
  const std::size_t match = static_cast<std::size_t>(m->index);
  const Pose T_wl_match = poses[match] * imuToLidar(keyframes[match]);
  const Mat3 R_wl_query = (poses[static_cast<std::size_t>(query)] * T_il).linear();
  const Mat3 R_tilt =
      Eigen::AngleAxisd(-headingOf(R_wl_query), Vec3::UnitZ()).toRotationMatrix() * R_wl_query;
  Pose guess = Pose::Identity();
  guess.linear() = Eigen::AngleAxisd(headingOf(T_wl_match.linear()) + m->yaw, Vec3::UnitZ())
                       .toRotationMatrix() *
                   R_tilt;
  guess.translation() = T_wl_match.translation();
  out.push_back({LoopSource::ScanContext, query, m->index, guess});
  return out;
}

registration::RegistrationResult LoopDetector::registerTwoStage(const registration::LocalMap& map,
                                                                const odometry::Keyframe& query,
                                                                const Pose& guess) const {
  registration::MatcherParams coarse = params_.matcher;
  coarse.association.max_neighbor_distance = params_.coarse_radius;
  coarse.association.max_residual = params_.coarse_radius;
  coarse.association.kernel_scale = 0.5;
  coarse.translation_tolerance = 1e-3;
  coarse.rotation_tolerance = 1e-3;
  coarse.max_iterations = params_.coarse_iterations;
  const registration::RegistrationResult first =
      registration::registerScan(map, query.edges, query.planes, guess, coarse);
  const Pose start = first.iterations > 0 ? first.T_world_lidar : guess;
  registration::MatcherParams fine = params_.matcher;
  fine.max_iterations = params_.fine_iterations;
  return registration::registerScan(map, query.edges, query.planes, start, fine);
}

std::optional<LoopConstraint> LoopDetector::verify(const LoopCandidate& c,
                                                   const std::vector<odometry::Keyframe>& keyframes,
                                                   const std::vector<Pose>& poses,
                                                   const std::vector<double>& path,
                                                   LoopRejection* reason) const {
  auto reject = [&](LoopRejection r) -> std::optional<LoopConstraint> {
    if (reason) *reason = r;
    return std::nullopt;
  };
  const odometry::Keyframe& q = keyframes.at(static_cast<std::size_t>(c.query));
  const Pose T_il = imuToLidar(q);
  registration::LocalMap map(params_.map);
  const int n = static_cast<int>(keyframes.size());
  for (int j = std::max(0, c.match - params_.search_num); j <= std::min(n - 1, c.match + params_.search_num); ++j) {
    const odometry::Keyframe& kf = keyframes[static_cast<std::size_t>(j)];
    if (kf.t > q.t - params_.time_diff) continue;
    const Pose T_wl = poses[static_cast<std::size_t>(j)] * imuToLidar(kf);
    map.addKeyframe(j, registration::transformCloud(kf.edges, T_wl), registration::transformCloud(kf.planes, T_wl));
  }
  const registration::RegistrationResult r = registerTwoStage(map, q, c.T_world_lidar_guess);
  const int matched = r.edge_correspondences + r.plane_correspondences;
  const double features = static_cast<double>(q.edges.size() + q.planes.size());
  // First: a direction the geometry does not measure is the cause of whatever else fails.
  if (r.iterations > 0 &&
      weakestTranslationPerCorrespondence(r.degeneracy, matched) < params_.min_translation_per_correspondence) {
    return reject(LoopRejection::WeakTranslation);
  }
  if (!r.converged) return reject(LoopRejection::NotConverged);
  if (matched < params_.min_correspondences || matched < params_.min_inlier_ratio * features) {
    return reject(LoopRejection::Correspondences);
  }
  if (r.fitness > params_.max_fitness) return reject(LoopRejection::Fitness);

  Pose perturbed = c.T_world_lidar_guess;
  perturbed.translation() += params_.perturb_translation * Vec3(0.6, -0.8, 0.0);
  perturbed.linear() = Eigen::AngleAxisd(params_.perturb_rotation, Vec3::UnitZ()).toRotationMatrix() * perturbed.linear();
  const registration::RegistrationResult again = registerTwoStage(map, q, perturbed);
  const Pose diff = r.T_world_lidar.inverse() * again.T_world_lidar;
  if (!again.converged || diff.translation().norm() > params_.consistency_translation ||
      rotationAngle(diff.linear()) > params_.consistency_rotation) {
    return reject(LoopRejection::Inconsistent);
  }

  const Pose T_world_imu_loop = r.T_world_lidar * T_il.inverse();
  const Pose correction = poses[static_cast<std::size_t>(c.query)].inverse() * T_world_imu_loop;
  const double travelled = path.at(static_cast<std::size_t>(c.query)) - path.at(static_cast<std::size_t>(c.match));
  if (correction.translation().norm() > params_.max_correction + params_.correction_per_metre * travelled ||
      rotationAngle(correction.linear()) > params_.max_rotation + params_.rotation_per_metre * travelled) {
    return reject(LoopRejection::Implausible);
  }

  LoopConstraint loop;
  loop.source = c.source;
  loop.match = c.match;
  loop.query = c.query;
  const Pose& T_match = poses[static_cast<std::size_t>(c.match)];
  loop.T_match_query = T_match.inverse() * T_world_imu_loop;
  loop.information = clampInformation(
      relativeInformation(params_.information_scale * r.information, T_match, r.T_world_lidar, T_il), params_.bounds);
  loop.fitness = r.fitness;
  loop.correspondences = matched;
  return loop;
}

std::optional<LoopConstraint> LoopDetector::detect(int query, const std::vector<odometry::Keyframe>& keyframes,
                                                   const std::vector<Pose>& poses,
                                                   const std::vector<double>& path) {
  ++counters_.checks;
  for (const LoopCandidate& candidate : findCandidates(query, keyframes, poses)) {
    ++(candidate.source == LoopSource::Distance ? counters_.distance_candidates
                                                : counters_.scan_context_candidates);
    LoopRejection reason{};
    std::optional<LoopConstraint> loop = verify(candidate, keyframes, poses, path, &reason);
    if (loop) {
      ++counters_.accepted;
      return loop;
    }
    ++counters_.rejected[static_cast<std::size_t>(reason)];
  }
  return std::nullopt;
}

}  // namespace liosam::graph
