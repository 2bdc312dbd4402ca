#include "liosam/eval/loop_check.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "liosam/core/so3.hpp"
#include "liosam/eval/association.hpp"

namespace liosam::eval {

LoopCheck checkLoops(const Trajectory& gt, const std::vector<double>& keyframe_times,
                     const PoseGraphExport& graph, const LoopCheckOptions& options) {
  Trajectory sorted = gt;
  std::stable_sort(sorted.begin(), sorted.end(),
                   [](const StampedPose& a, const StampedPose& b) { return a.t < b.t; });
  LoopCheck check;
  const auto n = static_cast<int>(keyframe_times.size());
  for (const GraphEdge& e : graph.edges) {
    if (e.from < 0 || e.to < 0 || e.from >= n || e.to >= n || std::abs(e.to - e.from) <= 1) continue;
    Pose a, b;
    if (!interpolate(sorted, keyframe_times[e.from], options.max_gap, a) ||
        !interpolate(sorted, keyframe_times[e.to], options.max_gap, b)) {
      ++check.unchecked;
      continue;
    }
    const Pose error = (a.inverse() * b).inverse() * e.relative;
    const double dt = error.translation().norm();
    const double dr = so3::log(Mat3(error.linear())).norm() * 180.0 / M_PI;
    ++check.loops;
    if (dt > options.max_translation || dr > options.max_rotation) ++check.wrong;
    check.worst_translation = std::max(check.worst_translation, dt);
    check.worst_rotation = std::max(check.worst_rotation, dr);
  }
  return check;
}

}  // namespace liosam::eval
