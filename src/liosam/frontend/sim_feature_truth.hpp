#pragma once
// Test support for feature tests on liosam_sim worlds: what a point lies on and how far it
// is from the world's edge lines. Used by frontend_sim_test only.
//
// Edge lines are the 12 edges of every box and, for boxes standing on the ground
// (buildings, walls; their bottoms are sunk below it), the crease where a face meets the
// terrain: a concave edge LOAM's smoothness sees like a corner. Poles and tree trunks are
// vertical cylinders (radius <= 0.35 m): the whole cylinder is a line-like structure.
#include <cstddef>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "liosam/core/config.hpp"
#include "liosam/core/types.hpp"
#include "liosam/frontend/front_end.hpp"
#include "liosam/sim/world.hpp"

namespace liosam::frontend::test {

enum class Site { Ground, Building, Wall, Car, Pole, Trunk, Foliage };

const char* toString(Site site);

struct SurfaceTruth {
  Site site = Site::Ground;
  double surface_distance = 0.0;  // m, to the site's surface (0 inside foliage)
  double line_distance = std::numeric_limits<double>::infinity();  // m, to the nearest edge line
};

class WorldTruth {
 public:
  explicit WorldTruth(const sim::World& world);

  /// The nearest solid surface (ground, box, cylinder); foliage instead when that surface
  /// is more than `on_surface` away and p is in a crown.
  SurfaceTruth at(const Vec3& p_world, double on_surface) const;

 private:
  const sim::World& world_;
  std::vector<Site> box_site_;       // per box
  std::vector<Site> cylinder_site_;  // per cylinder
};

struct FeatureQuality {
  std::size_t edges = 0, edges_ok = 0, planes = 0, planes_ok = 0;
  std::map<Site, std::size_t> wrong_edges;  // by what they lie on
  void add(const FeatureQuality& other);
  double edgeShare() const;
  double planeShare() const;
  /// Share of the edges that lie on a box face (building, wall, car) instead of an edge.
  double edgesOnFaces() const;
};

/// What "an edge feature lies on a simulated edge" means here: the point lies on a pole or a
/// tree trunk (a vertical cylinder of radius <= 0.35 m: every point of it is within its
/// radius of the axis, the line LIO-SAM's point-to-line residual fits), or it is within
/// 3 sigma (range noise) + s of an edge line: a box edge (building and wall corners, roof
/// lines, wall tops, car outlines) or the crease where a wall meets the ground. s is the
/// distance from the point to its nearer ring neighbour on the same surface (at most 2
/// columns away, no depth jump > 0.3 m between them): the ring samples a surface every s
/// metres, so the sample next to an edge is up to one spacing from it, about one range-image
/// cell on a face seen square-on and several on one seen obliquely; a point farther than that
/// from every edge line has a sample of the same surface between it and the edge, i.e. it
/// lies on a face. Everything else is wrong: faces, the ground, foliage, spurious returns.
/// A planar feature (a voxel centroid) is right on the ground or a box face within half a
/// voxel leaf (points of a voxel straddling a crease average to within that of both).
///
/// `r` is processScan's result for `scan` (a complete cloud: the same range image is
/// rebuilt to find each feature's ring neighbours); T_world_lidar at r.scan_end_time.
FeatureQuality featureQuality(const sim::World& world, double range_noise,
                              const Pose& T_world_lidar, const LidarScan& scan,
                              const FrontEndResult& r, const Config& config);

/// One line: counts, shares, wrong edges by site.
void report(const std::string& what, const FeatureQuality& q);

}  // namespace liosam::frontend::test
