#pragma once
// Accuracy of an estimated trajectory against ground truth.
//
// Definitions (all on poses matched by time, GT interpolated, see association.hpp):
//  - ATE: after aligning the estimate onto GT (Options::alignment), the RMSE/mean/median/max
//    of |p_gt - p_est| and of the rotation angle of R_gt^T R_est.
//  - RPE per distance (KITTI): for segments of GT path length L (100, 200, ... 800 m, those
//    shorter than the path), from starts every ~1 m of path: E = (G_i^-1 G_j)^-1 (E_i^-1 E_j);
//    translation error |t(E)| / L in %, rotation angle(E) / L in deg/m; averaged.
//  - RPE per time: the same over dt = Options::rpe_delta (1 s), in m and deg.
//  - End-to-end error: the estimate is moved rigidly so that its FIRST pose equals the GT's
//    first pose; the error is the distance between the estimated and true LAST positions
//    (for a loop this is the paper's "return to start" error up to GT's own closure).
//  - Drift: end-to-end error / GT path length, in %.
//  - Path length: GT path length over the matched span.
#include <string>
#include <vector>

#include "liosam/core/types.hpp"
#include "liosam/eval/alignment.hpp"

namespace liosam::eval {

struct Options {
  Alignment alignment = Alignment::SE3;
  double max_gap = 0.5;     // s, longest GT gap to interpolate across
  std::vector<double> segment_lengths = {100, 200, 300, 400, 500, 600, 700, 800};
  double segment_start_spacing = 1.0;  // m of path between segment starts
  double rpe_delta = 1.0;   // s
};

struct ErrorStats {
  double rmse = 0.0, mean = 0.0, median = 0.0, max = 0.0, std = 0.0;
  std::size_t count = 0;
};

ErrorStats errorStats(std::vector<double> values);

struct SegmentError {
  double length = 0.0;               // m
  double translation_percent = 0.0;  // mean |t(E)| / L * 100
  double rotation_deg_per_m = 0.0;   // mean angle(E) / L
  std::size_t count = 0;
};

struct Result {
  std::size_t gt_poses = 0, est_poses = 0, matched = 0;
  double duration = 0.0;     // s of the matched span
  double path_length = 0.0;  // m of GT over the matched span
  Alignment alignment = Alignment::SE3;
  Similarity align;          // applied to the estimate
  ErrorStats ate_translation;  // m
  ErrorStats ate_rotation;     // deg
  std::vector<SegmentError> segments;  // one per length the path is long enough for
  double rpe_translation_percent = 0.0;  // mean over all segments of all lengths
  double rpe_rotation_deg_per_m = 0.0;
  ErrorStats rpe_delta_translation;  // m per rpe_delta
  ErrorStats rpe_delta_rotation;     // deg per rpe_delta
  double rpe_delta = 1.0;
  double end_to_end = 0.0;     // m
  double drift_percent = 0.0;  // end_to_end / path_length * 100
  // Per matched pose, for plots: time, GT position, aligned estimate, translation error.
  std::vector<double> times;
  std::vector<Vec3> gt_positions, est_positions;
  std::vector<double> errors;
};

/// Throws std::invalid_argument when fewer than two poses match.
Result evaluate(const Trajectory& gt, const Trajectory& est, const Options& options = {});

}  // namespace liosam::eval
