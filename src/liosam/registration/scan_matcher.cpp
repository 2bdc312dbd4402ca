#include "liosam/registration/scan_matcher.hpp"

#include <cmath>
#include <optional>

#include "liosam/core/so3.hpp"
#include "liosam/registration/residuals.hpp"

namespace liosam::registration {

MatcherParams matcherParamsFrom(const Config& config) {
  MatcherParams params;
  params.max_iterations = config.mapping.max_iterations;
  return params;
}

namespace {

/// Upper triangle of H += w * row^T row.
inline void addOuter(const Matrix16d& row, double w, Matrix6d* H) {
  for (int j = 0; j < 6; ++j) {
    const double wj = w * row(j);
    for (int i = 0; i <= j; ++i) (*H)(i, j) += wj * row(i);
  }
}

}  // namespace

NormalEquations buildNormalEquations(const Correspondences& correspondences,
                                     const Pose& T_world_lidar, bool with_unweighted) {
  const Eigen::Matrix3d R = T_world_lidar.linear();
  const Eigen::Vector3d t = T_world_lidar.translation();
  NormalEquations ne;
  Matrix36d J3;
  for (const LineCorrespondence& c : correspondences.lines) {
    const Eigen::Vector3d r = lineResidual(c, R, t, c.point_lidar, &J3);
    for (int k = 0; k < 3; ++k) {
      const Matrix16d row = J3.row(k);
      addOuter(row, c.weight, &ne.H);
      if (with_unweighted) addOuter(row, 1.0, &ne.H_unweighted);
      ne.g.noalias() += (c.weight * r(k)) * row.transpose();
    }
    ne.squared_residuals += r.squaredNorm();
  }
  Matrix16d J1;
  for (const PlaneCorrespondence& c : correspondences.planes) {
    const double r = planeResidual(c, R, t, c.point_lidar, &J1);
    addOuter(J1, c.weight, &ne.H);
    if (with_unweighted) addOuter(J1, 1.0, &ne.H_unweighted);
    ne.g.noalias() += (c.weight * r) * J1.transpose();
    ne.squared_residuals += r * r;
  }
  ne.H = ne.H.selfadjointView<Eigen::Upper>();
  ne.H_unweighted = ne.H_unweighted.selfadjointView<Eigen::Upper>();
  return ne;
}

Pose applyIncrement(const Pose& T, const Vector6d& increment) {
  const Quat q = (Quat(T.linear()) * so3::exp<double>(increment.tail<3>())).normalized();
  Pose out = Pose::Identity();
  out.linear() = q.toRotationMatrix();
  out.translation() = T.translation() + increment.head<3>();
  return out;
}

RegistrationResult registerScan(const LocalMap& map, const PointCloud& edges_lidar,
                                const PointCloud& planes_lidar, const Pose& T_world_lidar_guess,
                                const MatcherParams& params) {
  RegistrationResult result;
  result.T_world_lidar = T_world_lidar_guess;
  Associator first(map, edges_lidar, planes_lidar, params.association);
  std::optional<Associator> held_associator;
  Associator* associator = &first;
  Correspondences correspondences;
  Matrix6d keep = Matrix6d::Identity();  // I - P, projector on the constrained directions
  Matrix6d free = Matrix6d::Identity();  // I minus the held weak translations
  for (int iteration = 0; iteration < params.max_iterations; ++iteration) {
    Correspondences current = associator->associate(result.T_world_lidar);
    if (current.size() < params.min_correspondences) break;
    correspondences = std::move(current);
    NormalEquations ne =
        buildNormalEquations(correspondences, result.T_world_lidar, iteration == 0);
    if (iteration == 0) {
      result.degeneracy = analyzeDegeneracy(ne.H_unweighted, params.degeneracy_threshold);
      keep -= result.degeneracy.projector;
      result.weak_translation = findWeakTranslation(ne.H_unweighted, correspondences.size(),
                                                    params.weak_translation_per_correspondence);
      if (params.hold_weak_translation) free -= result.weak_translation.projector;
      if (params.hold_weak_translation && result.weak_translation.any() && params.held_association) {
        held_associator.emplace(map, edges_lidar, planes_lidar, *params.held_association);
        Correspondences held = held_associator->associate(result.T_world_lidar);
        if (held.size() >= params.min_correspondences) {  // else: the first association
          associator = &*held_associator;
          correspondences = std::move(held);
          ne = buildNormalEquations(correspondences, result.T_world_lidar, false);
        }
      }
    }
    const Vector6d step = keep * solveNormalEquations(free * ne.H * free, free * ne.g);
    result.T_world_lidar = applyIncrement(result.T_world_lidar, step);
    result.iterations = iteration + 1;
    if (step.head<3>().norm() < params.translation_tolerance &&
        step.tail<3>().norm() < params.rotation_tolerance) {
      result.converged = true;
      break;
    }
  }
  result.map_searches = first.searches() + (held_associator ? held_associator->searches() : 0);
  if (correspondences.size() == 0) return result;
  const NormalEquations at_solution =
      buildNormalEquations(correspondences, result.T_world_lidar, false);
  result.information = at_solution.H / (params.point_sigma * params.point_sigma);
  result.edge_correspondences = static_cast<int>(correspondences.lines.size());
  result.plane_correspondences = static_cast<int>(correspondences.planes.size());
  result.fitness = std::sqrt(at_solution.squared_residuals / correspondences.size());
  return result;
}

}  // namespace liosam::registration
