#include "liosam/frontend/smoothness.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include <tbb/parallel_for.h>

namespace liosam::frontend {
namespace {

/// Runs f(ring) for every row of the scan, rows in parallel: each call writes only its own
/// ring's entries, so the result is the same as in sequence.
template <typename F>
void forEachRing(const ProjectedScan& scan, const F& f) {
  tbb::parallel_for(0, scan.rows, [&](int r) { f(Ring{scan.row_begin[r], scan.row_begin[r + 1]}); });
}

/// linked[k]: point k of the ring (index from ring.begin) and the one after it along the
/// loop are neighbours (column gap below occlusion_max_column_gap).
std::vector<std::uint8_t> linkedPairs(const ProjectedScan& scan, const Ring& ring,
                                      const SmoothnessParams& params) {
  const int n = ring.size();
  const auto& pts = scan.points;
  std::vector<std::uint8_t> linked(n);
  for (int k = 0; k < n; ++k) {
    const int next = k + 1 < n ? k + 1 : 0;
    linked[k] = columnGap(pts[ring.begin + k].column, pts[ring.begin + next].column,
                          scan.columns) < params.occlusion_max_column_gap;
  }
  return linked;
}

/// For each point of the ring, how many points follow it in `direction` (+1 or -1) along
/// the loop without a break in `linked` (linkedPairs), at most `cap` (< ring size).
std::vector<std::uint8_t> linkedAlong(const std::vector<std::uint8_t>& linked, int cap,
                                      int direction) {
  const int n = static_cast<int>(linked.size());
  // Twice around the loop against the direction, so that runs crossing the ring's start
  // are complete (cap < n).
  std::vector<std::uint8_t> run(n, 0);
  const auto extend = [&](int k, int neighbour, bool link) {
    run[k] = link ? static_cast<std::uint8_t>(std::min(cap, 1 + run[neighbour])) : 0;
  };
  for (int pass = 0; pass < 2; ++pass) {
    if (direction > 0) {
      for (int k = n - 1; k >= 0; --k) extend(k, k + 1 < n ? k + 1 : 0, linked[k]);
    } else {
      for (int k = 0; k < n; ++k) {
        const int previous = k > 0 ? k - 1 : n - 1;
        extend(k, previous, linked[previous]);
      }
    }
  }
  return run;
}

}  // namespace

int surfaceRun(const ProjectedScan& scan, const Ring& ring, int i, const SmoothnessParams& params,
               int direction) {
  const auto& pts = scan.points;
  int n = 0;
  for (int last = i; n < params.half_window && n + 1 < ring.size(); ++n) {
    const int k = ring.step(last, direction);
    const int from = direction > 0 ? last : k, to = direction > 0 ? k : last;
    if (columnGap(pts[from].column, pts[to].column, scan.columns) >=
            params.occlusion_max_column_gap ||
        std::abs(pts[k].range - pts[last].range) > params.occlusion_depth) {
      break;
    }
    last = k;
  }
  return n;
}

std::vector<float> ringCurvature(const ProjectedScan& scan, const SmoothnessParams& params) {
  const int w = params.half_window;
  const auto& pts = scan.points;
  std::vector<float> curvature(pts.size(), -1.f);
  forEachRing(scan, [&](const Ring& ring) {
    if (ring.size() < 2 * w + 1) return;
    const std::vector<std::uint8_t> linked = linkedPairs(scan, ring, params);
    const std::vector<std::uint8_t> ahead = linkedAlong(linked, w, 1);
    const std::vector<std::uint8_t> behind = linkedAlong(linked, w, -1);
    for (int i = ring.begin; i < ring.end; ++i) {
      // The window stops at a column gap; both sides then use as many points as the
      // shorter one has, and the sum is scaled to a full window.
      const int m = std::min(behind[i - ring.begin], ahead[i - ring.begin]);
      if (m == 0) continue;
      double sum = -2.0 * m * pts[i].range;
      if (i - m >= ring.begin && i + m < ring.end) {  // no wrap: the same sums, unchecked
        for (int j = 1; j <= m; ++j) sum += static_cast<double>(pts[i - j].range) + pts[i + j].range;
      } else {
        for (int j = 1; j <= m; ++j) {
          sum += static_cast<double>(pts[ring.step(i, -j)].range) + pts[ring.step(i, j)].range;
        }
      }
      sum *= static_cast<double>(w) / m;
      curvature[i] = static_cast<float>(sum * sum);
    }
  });
  return curvature;
}

std::vector<std::uint8_t> unreliablePoints(const ProjectedScan& scan,
                                           const SmoothnessParams& params) {
  const int w = params.half_window;
  const auto& pts = scan.points;
  std::vector<std::uint8_t> bad(pts.size(), 0);
  forEachRing(scan, [&](const Ring& ring) {
    if (ring.size() < 2 * w + 1) {
      std::fill(bad.begin() + ring.begin, bad.begin() + ring.end, 1);
      return;
    }
    for (int i = ring.begin; i < ring.end; ++i) {
      const int next = ring.step(i, 1);
      if (columnGap(pts[i].column, pts[next].column, scan.columns) >=
          params.occlusion_max_column_gap) {
        continue;
      }
      // Up to w + 1 points on the far side, as long as they are behind the near point:
      // by more than the jump, or at all while the far surface continues.
      const auto markBehind = [&](int far, int direction, float near_range) {
        float previous = pts[far].range;
        for (int k = 0; k <= w; ++k) {
          const int j = ring.step(far, direction * k);
          const float behind = pts[j].range - near_range;
          const bool continues = std::abs(pts[j].range - previous) <= params.occlusion_depth;
          if (!(behind > params.occlusion_depth || (behind > 0.f && continues))) break;
          bad[j] = 1;
          previous = pts[j].range;
        }
      };
      if (pts[i].range - pts[next].range > params.occlusion_depth) {
        markBehind(i, -1, pts[next].range);
      } else if (pts[next].range - pts[i].range > params.occlusion_depth) {
        markBehind(next, 1, pts[i].range);
      }
    }
    // Scattered returns (foliage): depth jumps back and forth inside the window, for
    // points on a surface piece shorter than w + 1 points.
    std::vector<std::int8_t> jump(ring.size());  // sign of the jump to the next point
    for (int i = ring.begin; i < ring.end; ++i) {
      const float d = pts[ring.step(i, 1)].range - pts[i].range;
      jump[i - ring.begin] = d > params.occlusion_depth ? 1 : d < -params.occlusion_depth ? -1 : 0;
    }
    // Jumps in the window [i - w, i + w) from a running count: fewer than
    // max_window_reversals + 1 cannot reverse max_window_reversals times.
    int jumps_in_window = 0;
    for (int k = -w; k < w; ++k) jumps_in_window += jump[ring.step(ring.begin, k) - ring.begin] != 0;
    for (int i = ring.begin; i < ring.end; ++i) {
      if (i > ring.begin) {
        jumps_in_window += (jump[ring.step(i, w - 1) - ring.begin] != 0) -
                           (jump[ring.step(i, -w - 1) - ring.begin] != 0);
      }
      if (jumps_in_window <= params.max_window_reversals) continue;
      int reversals = 0, last = 0;
      for (int k = -w; k < w; ++k) {
        const int j = jump[ring.step(i, k) - ring.begin];
        if (j == 0) continue;
        reversals += last != 0 && j != last;
        last = j;
      }
      if (reversals >= params.max_window_reversals &&
          surfaceRun(scan, ring, i, params, -1) + surfaceRun(scan, ring, i, params, 1) < w) {
        bad[i] = 1;
      }
    }
    for (int i = ring.begin; i < ring.end; ++i) {
      const float limit = params.parallel_ratio * pts[i].range;
      if (std::abs(pts[ring.step(i, -1)].range - pts[i].range) > limit &&
          std::abs(pts[ring.step(i, 1)].range - pts[i].range) > limit) {
        bad[i] = 1;
      }
    }
  });
  return bad;
}

std::vector<std::uint8_t> grazingPoints(const ProjectedScan& scan,
                                        const SmoothnessParams& params) {
  const double cos_limit = std::cos(params.min_incidence_deg * M_PI / 180.0);
  const auto& pts = scan.points;
  std::vector<std::uint8_t> grazing(pts.size(), 0);
  // Whether the segment from p to q lies within the limit angle of p's beam.
  const auto alongBeam = [&](const ProjectedPoint& p, const ProjectedPoint& q) {
    const Eigen::Vector3d v = (q.xyz - p.xyz).cast<double>();
    return std::abs(v.dot(p.xyz.cast<double>())) > cos_limit * v.norm() * p.range;
  };
  constexpr int kMaxRingGap = 2;  // columns
  forEachRing(scan, [&](const Ring& ring) {  // along the ring: only the nearer neighbour counts
    if (ring.size() < 2) return;
    for (int i = ring.begin; i < ring.end; ++i) {
      const int next = ring.step(i, 1);
      if (columnGap(pts[i].column, pts[next].column, scan.columns) > kMaxRingGap) continue;
      const int near = pts[i].range < pts[next].range ? i : next;
      const int far = near == i ? next : i;
      if (alongBeam(pts[far], pts[near])) grazing[far] = 1;
    }
  });
  // Across rings: grazing when a nearer neighbour above / below in the same column lies
  // along the beam, or the only one there is does (bottom ring on the ground).
  enum : std::uint8_t { kOne = 1, kTwo = 2, kNearAlong = 4, kFarAlong = 8 };
  std::vector<std::uint8_t> vertical(pts.size(), 0);
  const auto note = [&](int i, int j) {  // neighbour j of point i
    vertical[i] += kOne;  // kOne, then kTwo
    if (alongBeam(pts[i], pts[j])) vertical[i] |= pts[j].range < pts[i].range ? kNearAlong : kFarAlong;
  };
  for (int r = 0; r + 1 < scan.rows; ++r) {  // rows r and r + 1, matched by column
    int j = scan.row_begin[r + 1];
    const int j_end = scan.row_begin[r + 2];
    for (int i = scan.row_begin[r]; i < scan.row_begin[r + 1] && j < j_end; ++i) {
      while (j < j_end && pts[j].column < pts[i].column) ++j;
      if (j == j_end || pts[j].column != pts[i].column) continue;
      note(i, j);
      note(j, i);
    }
  }
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const std::uint8_t v = vertical[i];
    const bool single = (v & (kOne | kTwo)) == kOne;
    if ((v & kNearAlong) || (single && (v & kFarAlong))) grazing[i] = 1;
  }
  return grazing;
}

bool smoothnessPeak(const ProjectedScan& scan, const Ring& ring,
                    const std::vector<float>& curvature, int i, const SmoothnessParams& params) {
  if (curvature[i] < 0.f) return false;
  for (int direction : {-1, 1}) {
    const int n = surfaceRun(scan, ring, i, params, direction);
    for (int k = 1; k <= n; ++k) {
      if (curvature[ring.step(i, direction * k)] > curvature[i]) return false;
    }
  }
  return true;
}

}  // namespace liosam::frontend
