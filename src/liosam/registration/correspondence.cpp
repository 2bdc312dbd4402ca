#include "liosam/registration/correspondence.hpp"

#include <optional>

#include <Eigen/Eigenvalues>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace liosam::registration {

namespace {

/// Centroid and PCA (eigenvalues ascending) of the neighbours.
struct Scatter {
  Eigen::Vector3d mean;
  Eigen::Vector3d eigenvalues;
  Eigen::Matrix3d eigenvectors;  // columns, matching eigenvalues
};

Scatter scatterOf(const Neighbors& neighbors) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (int i = 0; i < neighbors.size; ++i) mean += neighbors.points[i];
  mean /= neighbors.size;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (int i = 0; i < neighbors.size; ++i) {
    const Eigen::Vector3d d = neighbors.points[i] - mean;
    covariance.noalias() += d * d.transpose();
  }
  covariance /= neighbors.size;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver;
  solver.computeDirect(covariance);
  return {mean, solver.eigenvalues(), solver.eigenvectors()};
}

std::optional<LineCorrespondence> matchEdge(const VoxelMap& map, const Eigen::Vector3d& point_lidar,
                                            const Eigen::Isometry3d& T_world_lidar,
                                            const AssociationParams& params) {
  const Eigen::Vector3d p = T_world_lidar * point_lidar;
  const Neighbors neighbors = map.knn(p, params.neighbors);
  if (neighbors.size < params.neighbors) return std::nullopt;
  const Scatter s = scatterOf(neighbors);
  if (!(s.eigenvalues(2) > params.edge_eigen_ratio * s.eigenvalues(1))) return std::nullopt;
  const Eigen::Vector3d u = s.eigenvectors.col(2).normalized();
  const double distance = u.cross(p - s.mean).norm();
  if (distance > params.max_residual) return std::nullopt;
  return LineCorrespondence{point_lidar, s.mean, u, robustWeight(distance, params.kernel_scale)};
}

std::optional<PlaneCorrespondence> matchPlane(const VoxelMap& map,
                                              const Eigen::Vector3d& point_lidar,
                                              const Eigen::Isometry3d& T_world_lidar,
                                              const AssociationParams& params) {
  const Eigen::Vector3d p = T_world_lidar * point_lidar;
  const Neighbors neighbors = map.knn(p, params.neighbors);
  if (neighbors.size < params.neighbors) return std::nullopt;
  const Scatter s = scatterOf(neighbors);
  const Eigen::Vector3d n = s.eigenvectors.col(0).normalized();
  const double offset = -n.dot(s.mean);
  for (int i = 0; i < neighbors.size; ++i) {
    if (std::abs(n.dot(neighbors.points[i]) + offset) > params.plane_max_deviation) {
      return std::nullopt;
    }
  }
  const double distance = std::abs(n.dot(p) + offset);
  if (distance > params.max_residual) return std::nullopt;
  return PlaneCorrespondence{point_lidar, n, offset, robustWeight(distance, params.kernel_scale)};
}

/// Matches every point into its own slot (so the result does not depend on the thread
/// schedule), then keeps the matched ones in input order.
template <typename Match, typename Correspondence>
void matchAll(const PointCloud& points, bool parallel, Match match,
              std::vector<Correspondence>* out) {
  std::vector<std::optional<Correspondence>> slots(points.size());
  const auto run = [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) slots[i] = match(points[i].template cast<double>());
  };
  if (parallel) {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, points.size(), 64),
                      [&](const tbb::blocked_range<std::size_t>& r) { run(r.begin(), r.end()); });
  } else {
    run(0, points.size());
  }
  out->clear();
  out->reserve(points.size());
  for (const auto& slot : slots) {
    if (slot) out->push_back(*slot);
  }
}

}  // namespace

Correspondences findCorrespondences(const LocalMap& map, const PointCloud& edges_lidar,
                                    const PointCloud& planes_lidar,
                                    const Eigen::Isometry3d& T_world_lidar,
                                    const AssociationParams& params) {
  Correspondences result;
  matchAll(edges_lidar, params.parallel,
           [&](const Eigen::Vector3d& p) { return matchEdge(map.edges(), p, T_world_lidar, params); },
           &result.lines);
  matchAll(planes_lidar, params.parallel,
           [&](const Eigen::Vector3d& p) { return matchPlane(map.planes(), p, T_world_lidar, params); },
           &result.planes);
  return result;
}

}  // namespace liosam::registration
