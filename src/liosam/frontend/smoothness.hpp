#pragma once
// LOAM's local smoothness on the range image and LIO-SAM's rejection of unreliable points,
// computed ring by ring on the occupied cells of a ProjectedScan (neighbours = adjacent
// occupied cells of the same row, as LIO-SAM's extracted cloud).
#include <cstdint>
#include <vector>

#include "liosam/frontend/projection.hpp"

namespace liosam::frontend {

struct SmoothnessParams {
  int half_window = 5;              // neighbours on each side
  float occlusion_depth = 0.3f;     // m, depth jump between neighbours marking an occlusion
  int occlusion_max_column_gap = 10;  // columns; wider gaps are not neighbours
  float parallel_ratio = 0.02f;     // both neighbours differ by more than this * range
};

/// c_i = (sum_{j=-w..w, j!=0} r_(i+j) - 2w r_i)^2 (ranges in m). Points closer than w to
/// either end of their ring have no full window and get -1.
std::vector<float> ringCurvature(const ProjectedScan& scan, const SmoothnessParams& params = {});

/// 1 for points that must not become features: no full window; on the far side of a depth
/// jump > occlusion_depth between neighbours fewer than occlusion_max_column_gap columns
/// apart (the w + 1 points behind the jump: they may be occluded in the next scan); or on
/// a surface nearly parallel to the beam (both neighbours' ranges differ by
/// > parallel_ratio * range).
std::vector<std::uint8_t> unreliablePoints(const ProjectedScan& scan,
                                           const SmoothnessParams& params = {});

}  // namespace liosam::frontend
