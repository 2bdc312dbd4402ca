#include "liosam/registration/correspondence.hpp"

#include <algorithm>
#include <atomic>
#include <optional>
#include <stdexcept>

#include <Eigen/Eigenvalues>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace liosam::registration {

namespace {

/// Centroid and PCA (eigenvalues ascending) of n points.
struct Scatter {
  Eigen::Vector3d mean;
  Eigen::Vector3d eigenvalues;
  Eigen::Matrix3d eigenvectors;  // columns, matching eigenvalues
};

Scatter scatterOf(const NeighborCache::Points& points, int n) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (int i = 0; i < n; ++i) mean += points[i];
  mean /= n;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d d = points[i] - mean;
    covariance.noalias() += d * d.transpose();
  }
  covariance /= n;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver;
  solver.computeDirect(covariance);
  return {mean, solver.eigenvalues(), solver.eigenvectors()};
}

/// LOAM's line test: the scatter is dominated by one direction.
bool fitLine(const NeighborCache::Points& points, int n, const AssociationParams& params,
             Eigen::Vector3d* point, Eigen::Vector3d* direction) {
  const Scatter s = scatterOf(points, n);
  if (!(s.eigenvalues(2) > params.edge_eigen_ratio * s.eigenvalues(1))) return false;
  *point = s.mean;
  *direction = s.eigenvectors.col(2).normalized();
  return true;
}

/// LOAM's plane test (no neighbour farther than plane_max_deviation from the PCA plane), on
/// neighbours that spread in two directions.
bool fitPlane(const NeighborCache::Points& points, int n, const AssociationParams& params,
              Eigen::Vector3d* normal, double* offset) {
  const Scatter s = scatterOf(points, n);
  if (!(s.eigenvalues(1) >= params.plane_min_spread * s.eigenvalues(2))) return false;
  *normal = s.eigenvectors.col(0).normalized();
  *offset = -normal->dot(s.mean);
  for (int i = 0; i < n; ++i) {
    if (std::abs(normal->dot(points[i]) + *offset) > params.plane_max_deviation) return false;
  }
  return true;
}

}  // namespace

Associator::Associator(const LocalMap& map, const PointCloud& edges_lidar,
                       const PointCloud& planes_lidar, const AssociationParams& params)
    : map_(map),
      edges_(edges_lidar),
      planes_(planes_lidar),
      params_(params),
      edge_states_(edges_lidar.size()),
      plane_states_(planes_lidar.size()) {
  if (params.neighbors < 3 || params.neighbors > NeighborCache::kMaxNeighbors) {
    throw std::invalid_argument("Associator: neighbors must be in [3, kMaxNeighbors]");
  }
  const double r = params.max_neighbor_distance;
  if (!(r > 0.0) || r > map.edges().searchRadius() || r > map.planes().searchRadius()) {
    throw std::invalid_argument(
        "Associator: max_neighbor_distance must be in (0, map search radius]");
  }
}

Correspondences Associator::associate(const Eigen::Isometry3d& T_world_lidar) {
  std::vector<std::optional<LineCorrespondence>> lines(edges_.size());
  std::vector<std::optional<PlaneCorrespondence>> planes(planes_.size());
  std::atomic<long> searches{0};
  const auto run = [&](std::size_t begin, std::size_t end) {
    long local_searches = 0;
    for (std::size_t i = begin; i < end; ++i) {
      const bool edge = i < edges_.size();
      const std::size_t j = edge ? i : i - edges_.size();
      PointState& st = edge ? edge_states_[j] : plane_states_[j];
      const Eigen::Vector3d point_lidar = (edge ? edges_[j] : planes_[j]).cast<double>();
      const Eigen::Vector3d p = T_world_lidar * point_lidar;
      NeighborCache::Points points;
      bool searched = false, changed = false;
      const bool enough =
          st.neighbors.nearest(edge ? map_.edges() : map_.planes(), p, params_.neighbors,
                               params_.max_neighbor_distance, &points, &searched, &changed);
      local_searches += searched ? 1 : 0;
      if (!enough) {
        st.fitted = false;
      } else if (changed) {
        st.fitted = edge ? fitLine(points, params_.neighbors, params_, &st.origin, &st.direction)
                         : fitPlane(points, params_.neighbors, params_, &st.origin, &st.offset);
      }
      if (!st.fitted) continue;
      if (edge) {
        const double distance = st.direction.cross(p - st.origin).norm();
        if (distance > params_.max_residual) continue;
        lines[j] = LineCorrespondence{point_lidar, st.origin, st.direction,
                                      robustWeight(distance, params_.kernel_scale)};
      } else {
        const double distance = std::abs(st.origin.dot(p) + st.offset);
        if (distance > params_.max_residual) continue;
        planes[j] = PlaneCorrespondence{point_lidar, st.origin, st.offset,
                                        robustWeight(distance, params_.kernel_scale)};
      }
    }
    searches += local_searches;
  };
  const std::size_t total = edges_.size() + planes_.size();
  if (params_.parallel) {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, total, 64),
                      [&](const tbb::blocked_range<std::size_t>& r) { run(r.begin(), r.end()); });
  } else {
    run(0, total);
  }
  searches_ += searches.load();
  Correspondences result;
  result.lines.reserve(lines.size());
  for (const auto& c : lines) {
    if (c) result.lines.push_back(*c);
  }
  result.planes.reserve(planes.size());
  for (const auto& c : planes) {
    if (c) result.planes.push_back(*c);
  }
  return result;
}

Correspondences findCorrespondences(const LocalMap& map, const PointCloud& edges_lidar,
                                    const PointCloud& planes_lidar,
                                    const Eigen::Isometry3d& T_world_lidar,
                                    const AssociationParams& params) {
  return Associator(map, edges_lidar, planes_lidar, params).associate(T_world_lidar);
}

}  // namespace liosam::registration
