#pragma once
// Loop factors checked against ground truth: a loop edge (between keyframes that are not
// consecutive) is wrong when its relative pose differs from the true relative pose of the
// two keyframes by more than max_translation or max_rotation (issue #7: 0.5 m or 2 deg).
#include <vector>

#include "liosam/core/types.hpp"
#include "liosam/output/g2o_file.hpp"

namespace liosam::eval {

struct LoopCheckOptions {
  double max_translation = 0.5;  // m
  double max_rotation = 2.0;     // deg
  double max_gap = 0.5;          // s, longest GT gap to interpolate across
};

struct LoopCheck {
  int loops = 0;      // loop edges whose keyframes both have ground truth
  int wrong = 0;
  int unchecked = 0;  // loop edges outside the ground truth
  double worst_translation = 0.0;  // m
  double worst_rotation = 0.0;     // deg
};

/// `keyframe_times` gives each graph vertex's time (vertex id = index); edges touching a
/// vertex without a time (e.g. the GPS frame vertex) are not loops and are skipped.
LoopCheck checkLoops(const Trajectory& gt, const std::vector<double>& keyframe_times,
                     const PoseGraphExport& graph, const LoopCheckOptions& options = {});

}  // namespace liosam::eval
