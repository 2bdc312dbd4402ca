#pragma once
// Pairs each estimated pose with the ground truth at the same time: GT is interpolated
// linearly in position and by slerp in rotation between the two GT samples around the
// estimate's stamp. Estimates outside the GT span, or where the bracketing GT samples are more
// than `max_gap` apart, are left out.
#include <vector>

#include "liosam/core/types.hpp"

namespace liosam::eval {

struct PosePair {
  double t = 0.0;
  Pose gt = Pose::Identity();
  Pose est = Pose::Identity();
};

/// Ground truth at time t, or false when t is outside it or in a gap longer than max_gap.
/// `gt` must be sorted by time.
bool interpolate(const Trajectory& gt, double t, double max_gap, Pose& out);

/// Sorts both inputs by time (stable) and pairs them. Non-finite poses are skipped.
std::vector<PosePair> associate(Trajectory gt, Trajectory est, double max_gap);

}  // namespace liosam::eval
