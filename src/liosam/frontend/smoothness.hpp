#pragma once
// LOAM's local smoothness on the range image and LIO-SAM's rejection of unreliable points,
// computed ring by ring on the occupied cells of a ProjectedScan. Neighbours are adjacent
// occupied cells of the same row, as in LIO-SAM's extracted cloud, except that a ring is
// the closed loop it is: its last point neighbours its first (LIO-SAM instead skips 5
// points at each end, which can push an edge off its true place).
#include <cstdint>
#include <vector>

#include "liosam/frontend/projection.hpp"

namespace liosam::frontend {

/// The points [begin, end) of one row, walked as a loop.
struct Ring {
  int begin = 0, end = 0;
  int size() const { return end - begin; }
  /// The point `offset` places after i along the loop (|offset| < size()).
  int step(int i, int offset) const {
    const int j = i + offset;
    return j < begin ? j + size() : j >= end ? j - size() : j;
  }
};

/// Columns from one ring point to the next one along the loop (wrapping at `columns`).
inline int columnGap(int from, int to, int columns) {
  const int d = to - from;
  return d < 0 ? d + columns : d;
}

struct SmoothnessParams {
  int half_window = 5;              // neighbours on each side
  float occlusion_depth = 0.3f;     // m, depth jump between neighbours marking an occlusion
  int occlusion_max_column_gap = 10;  // columns; wider gaps are not neighbours
  float parallel_ratio = 0.02f;     // both neighbours differ by more than this * range
  int max_window_reversals = 2;     // depth jumps changing direction: scattered returns
  double min_incidence_deg = 15.0;  // grazing below this angle between beam and surface
};

/// Points from i along the ring in `direction` (-1 or +1) on the same surface piece as i,
/// at most half_window: the walk stops before a column gap of occlusion_max_column_gap or
/// more, or a depth jump > occlusion_depth between consecutive points.
int surfaceRun(const ProjectedScan& scan, const Ring& ring, int i, const SmoothnessParams& params,
               int direction);

/// c_i = (sum_{j=-w..w, j!=0} r_(i+j) - 2w r_i)^2 (ranges in m). The window does not
/// cross a gap of occlusion_max_column_gap columns or more (no returns: sky, or a dropout)
/// to take points from an unrelated part of the scene: near a gap both sides use the m < w
/// points the shorter side has, and the sum is scaled by w / m. -1 where there is no
/// window: next to a gap, or on a ring with fewer than 2w + 1 points.
std::vector<float> ringCurvature(const ProjectedScan& scan, const SmoothnessParams& params = {});

/// 1 for points that must not become features: on a ring too short for a window; on the
/// far side of a depth jump > occlusion_depth between neighbours fewer than
/// occlusion_max_column_gap columns apart (up to w + 1 points behind the jump, as long as
/// they are more than occlusion_depth behind the near point, or behind it at all and
/// without a depth jump from the previous marked point: a far surface sloping towards the
/// sensor stays marked, while a steep surface before the jump does not spill the mark onto
/// the foreground; they may be occluded in the next scan, and their smoothness comes from
/// the near points in their window); on a surface nearly parallel to the beam (both
/// neighbours' ranges differ by > parallel_ratio * range); or among scattered returns such
/// as foliage (on a surface piece shorter than w + 1 points, the depth jumps >
/// occlusion_depth between consecutive points of the window change direction at least
/// max_window_reversals times; a pole in front of a wall changes it once, a steep surface
/// not at all, and a building next to foliage is a long surface piece: its silhouette
/// point stays an edge candidate).
std::vector<std::uint8_t> unreliablePoints(const ProjectedScan& scan,
                                           const SmoothnessParams& params = {});

/// Whether point i of `ring` has a smoothness and no point of its surface piece within
/// half_window along the ring (see surfaceRun) is sharper. Only such peaks may become
/// edges: a point next to a sharper one (a corner sample, or a silhouette point) owes its
/// smoothness to that feature, and picking it when the sharper point is rejected
/// (grazing, occlusion, foliage) or sits in the next sector would place the edge cells off.
bool smoothnessPeak(const ProjectedScan& scan, const Ring& ring,
                    const std::vector<float>& curvature, int i,
                    const SmoothnessParams& params = {});

/// 1 for points where the beam grazes the surface, as on distant ground or a wall seen
/// edge-on: a neighbour in the range image lies within min_incidence_deg of the point's
/// beam and is nearer to the sensor (the surface recedes from it to the point). The
/// neighbours are the points of the rings above and below in the same column (a farther
/// one counts too when it is the only one: the bottom ring on the ground) and the next
/// points on the ring (at most 2 columns away). There range jumps come from small shape
/// changes magnified by 1 / sin(incidence) and the samples are too sparse to place an
/// edge, so such points are not edge candidates. (The top of a pole in front of a wall,
/// or its silhouette on the ring, has only farther neighbours along the beam: no grazing.
/// Rows are those of the range image, i.e. rings downsample_rate apart.)
std::vector<std::uint8_t> grazingPoints(const ProjectedScan& scan,
                                        const SmoothnessParams& params = {});

}  // namespace liosam::frontend
