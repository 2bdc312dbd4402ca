#include "liosam/eval/loop_check.hpp"

#include <gtest/gtest.h>

namespace liosam::eval {
namespace {

// A square walk: 40 poses 1 s apart, back at the start.
Trajectory squareWalk() {
  Trajectory gt;
  for (int i = 0; i <= 40; ++i) {
    const int side = std::min(i / 10, 3), step = i - 10 * side;
    const Vec3 corners[4] = {{0, 0, 0}, {10, 0, 0}, {10, 10, 0}, {0, 10, 0}};
    const Vec3 dirs[4] = {{1, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {0, -1, 0}};
    Pose T = Pose::Identity();
    T.translation() = corners[side] + dirs[side] * step;
    T.linear() = Eigen::AngleAxisd(M_PI / 2 * side, Vec3::UnitZ()).toRotationMatrix();
    gt.push_back({static_cast<double>(i), T});
  }
  return gt;
}

GraphEdge edgeFromTruth(const Trajectory& gt, int from, int to) {
  GraphEdge e;
  e.from = from;
  e.to = to;
  e.relative = gt[from].pose.inverse() * gt[to].pose;
  return e;
}

TEST(LoopCheck, CountsLoopsOffByMoreThanTheBounds) {
  const Trajectory gt = squareWalk();
  std::vector<double> times;
  for (const auto& s : gt) times.push_back(s.t);
  PoseGraphExport graph;
  graph.edges.push_back(edgeFromTruth(gt, 3, 4));   // odometry: not a loop
  graph.edges.push_back(edgeFromTruth(gt, 0, 40));  // right loop
  GraphEdge off_in_position = edgeFromTruth(gt, 1, 39);
  off_in_position.relative.translation() += Vec3(0.0, 0.6, 0.0);
  graph.edges.push_back(off_in_position);
  GraphEdge off_in_angle = edgeFromTruth(gt, 2, 38);
  off_in_angle.relative.linear() =
      off_in_angle.relative.linear() * Eigen::AngleAxisd(3.0 * M_PI / 180, Vec3::UnitX()).toRotationMatrix();
  graph.edges.push_back(off_in_angle);
  GraphEdge gps_frame = edgeFromTruth(gt, 0, 5);
  gps_frame.from = 41;  // the ENU-frame vertex: no time, not a loop
  graph.edges.push_back(gps_frame);

  const LoopCheck check = checkLoops(gt, times, graph);
  EXPECT_EQ(check.loops, 3);
  EXPECT_EQ(check.wrong, 2);
  EXPECT_EQ(check.unchecked, 0);
  EXPECT_NEAR(check.worst_translation, 0.6, 1e-9);
  EXPECT_NEAR(check.worst_rotation, 3.0, 1e-6);
}

TEST(LoopCheck, KeyframesOutsideTheGroundTruthAreUnchecked) {
  const Trajectory gt = squareWalk();
  std::vector<double> times;
  for (const auto& s : gt) times.push_back(s.t + 100.0);
  PoseGraphExport graph;
  graph.edges.push_back(edgeFromTruth(gt, 0, 40));
  const LoopCheck check = checkLoops(gt, times, graph);
  EXPECT_EQ(check.loops, 0);
  EXPECT_EQ(check.unchecked, 1);
}

}  // namespace
}  // namespace liosam::eval
