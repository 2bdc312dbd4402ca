#pragma once
// Ring-free feature selection for clouds without scan lines (Livox-style non-repetitive
// patterns): the shape of each sample point's k nearest neighbours decides. With the
// covariance eigenvalues l1 >= l2 >= l3 of the neighbourhood and s_i = sqrt(l_i):
//   variation  = l3 / (l1 + l2 + l3)  (0 on a plane; large at creases and on poles: the
//                                      neighbourhood analogue of LOAM's smoothness)
//   linearity  = (s1 - s2) / s1       (1 on a line: wires, thin poles)
//   planarity  = (s2 - s3) / s1       (1 on a plane)
// The cloud is first thinned to one sample per voxel of `sample_leaf` (the first point in
// input order), so a neighbourhood spans a few decimetres whatever the density;
// neighbours are searched among the samples (nanoflann k-d tree). Edges are samples with
// a high variation or linearity; planes are flat (low variation), two-dimensional (high
// planarity) samples, downsampled with FeatureConfig::odometry_surf_leaf.
#include "liosam/core/config.hpp"
#include "liosam/frontend/feature_extraction.hpp"
#include "liosam/frontend/point_cloud.hpp"

namespace liosam::frontend {

struct NeighbourhoodParams {
  int neighbours = 10;               // k, including the sample point itself
  float max_neighbour_distance = 1.0f;  // m; farther neighbourhoods are not judged
  double sample_leaf = 0.2;          // m
  double min_edge_variation = 0.04;
  double min_edge_linearity = 0.8;
  double max_plane_variation = 0.005;
  double min_plane_planarity = 0.5;
};

/// Shape descriptors of a set of points (at least 3).
struct Shape {
  double linearity = 0.0;
  double planarity = 0.0;
  double variation = 0.0;
};
Shape shapeOf(const PointCloud& points, const std::vector<std::uint32_t>& indices);

FeatureSet extractNeighbourhoodFeatures(const PointCloud& points, const FeatureConfig& config,
                                        const NeighbourhoodParams& params = {});

}  // namespace liosam::frontend
