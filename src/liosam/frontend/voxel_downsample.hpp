#pragma once
// Voxel-grid downsampling: every axis-aligned cube of edge `leaf` (grid anchored at the
// origin of the cloud's frame) that holds points is represented once. Results come in the
// order of the voxels' integer coordinates (x, then y, then z), so they do not depend on
// the order of the input (centroids up to rounding of the sums). Non-finite points, and points more than 2^20 leaves from the
// origin on any axis (420 km at 0.4 m), are dropped.
#include <cstddef>
#include <vector>

#include "liosam/frontend/point_cloud.hpp"

namespace liosam::frontend {

/// The centroid of each occupied voxel. leaf <= 0 returns the finite points unchanged.
PointCloud voxelDownsample(const PointCloud& points, double leaf);

/// The index of the first input point (lowest index) in each occupied voxel.
/// leaf <= 0 returns the indices of all finite points.
std::vector<std::size_t> voxelRepresentatives(const PointCloud& points, double leaf);

}  // namespace liosam::frontend
