#include "liosam/frontend/neighbourhood_features.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>
#include <nanoflann.hpp>

#include "liosam/frontend/voxel_downsample.hpp"

namespace liosam::frontend {
namespace {

struct CloudAdaptor {
  const PointCloud& points;
  std::size_t kdtree_get_point_count() const { return points.size(); }
  float kdtree_get_pt(std::size_t i, std::size_t dim) const { return points[i][dim]; }
  template <class BBox>
  bool kdtree_get_bbox(BBox&) const {
    return false;
  }
};

using KdTree = nanoflann::KDTreeSingleIndexAdaptor<
    nanoflann::L2_Simple_Adaptor<float, CloudAdaptor>, CloudAdaptor, 3, std::uint32_t>;

}  // namespace

Shape shapeOf(const PointCloud& points, const std::vector<std::uint32_t>& indices) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (auto i : indices) mean += points[i].cast<double>();
  mean /= static_cast<double>(indices.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (auto i : indices) {
    const Eigen::Vector3d d = points[i].cast<double>() - mean;
    cov += d * d.transpose();
  }
  cov /= static_cast<double>(indices.size());
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver;
  solver.computeDirect(cov, Eigen::EigenvaluesOnly);
  const Eigen::Vector3d ev = solver.eigenvalues();  // ascending
  const double s1 = std::sqrt(std::max(ev(2), 0.0));
  const double s2 = std::sqrt(std::max(ev(1), 0.0));
  const double s3 = std::sqrt(std::max(ev(0), 0.0));
  Shape shape;
  const double sum = std::max(ev(0), 0.0) + std::max(ev(1), 0.0) + std::max(ev(2), 0.0);
  if (sum > 0.0) shape.variation = std::max(ev(0), 0.0) / sum;
  if (s1 > 0.0) {
    shape.linearity = (s1 - s2) / s1;
    shape.planarity = (s2 - s3) / s1;
  }
  return shape;
}

FeatureSet extractNeighbourhoodFeatures(const PointCloud& points, const FeatureConfig& config,
                                        const NeighbourhoodParams& params) {
  FeatureSet features;
  PointCloud samples;
  for (std::size_t i : voxelRepresentatives(points, params.sample_leaf)) samples.push_back(points[i]);
  const std::size_t k = static_cast<std::size_t>(std::max(params.neighbours, 3));
  if (samples.size() < k) return features;
  const CloudAdaptor adaptor{samples};
  KdTree tree(3, adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(10));
  const float max_sq = params.max_neighbour_distance * params.max_neighbour_distance;

  std::vector<std::uint32_t> indices(k);
  std::vector<float> sq_dist(k);
  PointCloud plane_candidates;
  for (const Eigen::Vector3f& sample : samples) {
    const std::size_t found = tree.knnSearch(sample.data(), k, indices.data(), sq_dist.data());
    if (found < k || sq_dist[found - 1] > max_sq) {
      ++features.unreliable;
      continue;
    }
    const Shape shape = shapeOf(samples, indices);
    if (shape.variation >= params.min_edge_variation ||
        shape.linearity >= params.min_edge_linearity) {
      features.edges.push_back(sample);
    } else if (shape.variation <= params.max_plane_variation &&
               shape.planarity >= params.min_plane_planarity) {
      plane_candidates.push_back(sample);
    }
  }
  features.plane_candidates = plane_candidates.size();
  features.planes = voxelDownsample(plane_candidates, config.odometry_surf_leaf);
  return features;
}

}  // namespace liosam::frontend
