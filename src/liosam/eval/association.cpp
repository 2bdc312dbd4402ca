#include "liosam/eval/association.hpp"

#include <algorithm>
#include <cmath>

namespace liosam::eval {
namespace {

bool finite(const StampedPose& p) {
  return std::isfinite(p.t) && p.pose.matrix().allFinite();
}

void sortByTime(Trajectory& tr) {
  tr.erase(std::remove_if(tr.begin(), tr.end(), [](const StampedPose& p) { return !finite(p); }),
           tr.end());
  std::stable_sort(tr.begin(), tr.end(),
                   [](const StampedPose& a, const StampedPose& b) { return a.t < b.t; });
}

}  // namespace

bool interpolate(const Trajectory& gt, double t, double max_gap, Pose& out) {
  if (gt.empty() || t < gt.front().t || t > gt.back().t) return false;
  const auto it = std::lower_bound(gt.begin(), gt.end(), t,
                                   [](const StampedPose& p, double v) { return p.t < v; });
  if (it->t == t) {
    out = it->pose;
    return true;
  }
  const StampedPose& b = *it;
  const StampedPose& a = *(it - 1);
  if (b.t - a.t > max_gap) return false;
  const double f = (t - a.t) / (b.t - a.t);
  const Quat qa(a.pose.linear()), qb(b.pose.linear());
  out = Pose::Identity();
  out.linear() = qa.slerp(f, qb).normalized().toRotationMatrix();
  out.translation() = (1.0 - f) * a.pose.translation() + f * b.pose.translation();
  return true;
}

std::vector<PosePair> associate(Trajectory gt, Trajectory est, double max_gap) {
  sortByTime(gt);
  sortByTime(est);
  std::vector<PosePair> pairs;
  pairs.reserve(est.size());
  for (const StampedPose& e : est) {
    Pose g;
    if (interpolate(gt, e.t, max_gap, g)) pairs.push_back({e.t, g, e.pose});
  }
  return pairs;
}

}  // namespace liosam::eval
