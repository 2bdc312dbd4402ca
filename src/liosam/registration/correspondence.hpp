#pragma once
// Scan-to-map correspondences as LIO-SAM/LOAM define them, for one pose guess:
//  - an edge point is matched to the line through its 5 nearest edge-map points when their
//    scatter is line-like (largest eigenvalue > edge_eigen_ratio x the middle one);
//  - a planar point is matched to the plane fitted (PCA) through its 5 nearest planar-map
//    points, unless one of them lies more than plane_max_deviation off that plane, or they
//    do not span a plane: middle eigenvalue below plane_min_spread x the largest. (Added to
//    LOAM's rules: on a sparse map, e.g. one VLP-16 scan, the 5 nearest ground points often
//    lie on one ring, a line, whose "plane" normal is any direction across the line. Such
//    matches cost nothing where the map was scanned from and pull the pose along the ground
//    as soon as the sensor moves; on the simulator's drive they were most of the plane
//    matches at the start and made the odometry diverge.)
// All 5 neighbours lie within max_neighbor_distance (1 m, LIO-SAM's test on the 5th).
//
// Residuals (metres, world frame), for p = T_world_lidar * point_lidar:
//   line:  r = u x (p - a)   (3-vector, |r| = distance to the line; same normal equations
//                             as the 2-D perpendicular residual, no square root at r = 0)
//   plane: r = n . p + d     (signed distance)
// Robust kernel: Cauchy, weight w = 1 / (1 + (|r| / kernel_scale)^2) evaluated at the pose
// of association and held fixed until the next association (iteratively reweighted least
// squares), so a scan's cost is sum_i w_i |r_i|^2 / sigma^2. Correspondences with
// |r| > max_residual are dropped.
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "liosam/registration/local_map.hpp"
#include "liosam/registration/neighbor_cache.hpp"
#include "liosam/registration/point_cloud.hpp"

namespace liosam::registration {

struct LineCorrespondence {
  Eigen::Vector3d point_lidar;  // the scan's edge point, lidar frame
  Eigen::Vector3d line_point;   // a point of the map line (neighbours' centroid), world
  Eigen::Vector3d direction;    // unit direction of the map line, world
  double weight = 1.0;          // robust-kernel weight
};

struct PlaneCorrespondence {
  Eigen::Vector3d point_lidar;  // the scan's planar point, lidar frame
  Eigen::Vector3d normal;       // unit normal of the map plane n . x + offset = 0, world
  double offset = 0.0;
  double weight = 1.0;
};

struct Correspondences {
  std::vector<LineCorrespondence> lines;
  std::vector<PlaneCorrespondence> planes;
  int size() const { return static_cast<int>(lines.size() + planes.size()); }
};

struct AssociationParams {
  int neighbors = 5;                 // LIO-SAM: 5
  double max_neighbor_distance = 1.0;  // m, all neighbours this near (LIO-SAM: 1 m);
                                       // at most the map's search radius
  double edge_eigen_ratio = 3.0;     // lambda1 > ratio * lambda2
  double plane_max_deviation = 0.2;  // m
  double plane_min_spread = 0.05;    // lambda2 >= spread * lambda3 (PCA, ascending)
  double kernel_scale = 0.1;         // m, Cauchy scale
  double max_residual = 1.0;         // m
  bool parallel = true;  // TBB over points, same result as sequential; 1.8x faster with a
                         // free second core, no gain when both are busy (measured)
};

/// Associates one scan's features (lidar frame) with a map, pose after pose, as the
/// Gauss-Newton iterations of the matcher or of an estimator move it. Every call returns
/// exactly what a fresh search at that pose would (findCorrespondences), but a point whose
/// nearest neighbours provably did not change (neighbor_cache.hpp) skips the map search, and
/// one whose neighbour set is unchanged also skips the line/plane fit. Each point has its own
/// slot, so the result is the same with and without `parallel`.
class Associator {
 public:
  /// `map` and the clouds must outlive the Associator. Throws std::invalid_argument unless
  /// 3 <= params.neighbors <= NeighborCache::kMaxNeighbors and max_neighbor_distance is
  /// positive and at most the search radius of both maps.
  Associator(const LocalMap& map, const PointCloud& edges_lidar, const PointCloud& planes_lidar,
             const AssociationParams& params = {});

  /// The correspondences at pose T_world_lidar, in input order (edges, then planes).
  Correspondences associate(const Eigen::Isometry3d& T_world_lidar);

  /// Number of map searches made so far (the other point updates reused their neighbours).
  long searches() const { return searches_; }

 private:
  /// A point's neighbours and what they fit.
  struct PointState {
    NeighborCache neighbors;
    bool fitted = false;  // the current neighbour set forms an acceptable line / plane
    Eigen::Vector3d origin = Eigen::Vector3d::Zero();     // line point, or plane normal
    Eigen::Vector3d direction = Eigen::Vector3d::Zero();  // line direction (lines only)
    double offset = 0.0;                                  // plane offset (planes only)
  };

  const LocalMap& map_;
  const PointCloud& edges_;
  const PointCloud& planes_;
  AssociationParams params_;
  std::vector<PointState> edge_states_;
  std::vector<PointState> plane_states_;
  long searches_ = 0;
};

/// One-shot association at pose T_world_lidar (Associator without memory).
Correspondences findCorrespondences(const LocalMap& map, const PointCloud& edges_lidar,
                                    const PointCloud& planes_lidar,
                                    const Eigen::Isometry3d& T_world_lidar,
                                    const AssociationParams& params = {});

/// Cauchy weight of a residual norm.
inline double robustWeight(double residual_norm, double kernel_scale) {
  const double x = residual_norm / kernel_scale;
  return 1.0 / (1.0 + x * x);
}

}  // namespace liosam::registration
