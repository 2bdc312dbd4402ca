#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "liosam/core/so3.hpp"
#include "liosam/graph/global_graph.hpp"
#include "liosam/graph/loop_closure.hpp"
#include "liosam/graph/sim_keyframes.hpp"
#include "liosam/graph/test_paths.hpp"

namespace liosam::graph {
namespace {

constexpr double kDeg = M_PI / 180.0;

std::vector<Pose> truePoses(const std::vector<odometry::Keyframe>& kfs) {
  std::vector<Pose> out;
  for (const auto& kf : kfs) out.push_back(kf.T_world_imu);
  return out;
}

/// The keyframes as a drifting odometry would place them (yaw drift per metre, scale error).
std::vector<Pose> drifted(const std::vector<odometry::Keyframe>& kfs, double yaw_per_metre, double scale) {
  const std::vector<Pose> truth = truePoses(kfs);
  return test_paths::integrate(truth.front(), test_paths::driftingOdometry(truth, yaw_per_metre, scale, 0.0, 0.0, 1));
}

/// An estimate that wandered off by `offset` (and `yaw`) between the first and the last 30 m
/// of the path (smoothly), the start and the end keeping their local shape.
std::vector<Pose> wandered(const std::vector<odometry::Keyframe>& kfs, const Vec3& offset, double yaw) {
  std::vector<double> s{0.0};
  for (std::size_t i = 1; i < kfs.size(); ++i)
    s.push_back(s.back() + (kfs[i].T_world_imu.translation() - kfs[i - 1].T_world_imu.translation()).norm());
  std::vector<Pose> out;
  for (std::size_t i = 0; i < kfs.size(); ++i) {
    const double x = std::clamp((s[i] - 30.0) / (s.back() - 60.0), 0.0, 1.0);
    const double w = x * x * (3.0 - 2.0 * x);
    Pose T = kfs[i].T_world_imu;
    T.linear() = Eigen::AngleAxisd(w * yaw, Vec3::UnitZ()).toRotationMatrix() * T.linear();
    T.translation() += w * offset;
    out.push_back(T);
  }
  return out;
}

std::vector<double> pathLengths(const std::vector<Pose>& poses) {
  std::vector<double> path{0.0};
  for (std::size_t i = 1; i < poses.size(); ++i)
    path.push_back(path.back() + (poses[i].translation() - poses[i - 1].translation()).norm());
  return path;
}

struct LoopRun {
  LoopCounters counters;
  int wrong = 0;
  int accepted_scan_context = 0;
};

/// Loop detection at every keyframe against the drifted poses; loops checked against truth.
LoopRun detectAll(const std::vector<Pose>& poses, const LoopClosureParams& params) {
  const auto& kfs = test_sim::campusLoop().keyframes;
  LoopDetector detector(params);
  const std::vector<double> path = pathLengths(poses);
  LoopRun run;
  for (std::size_t q = 0; q < kfs.size(); ++q) {
    detector.addKeyframe(kfs[q]);
    const auto loop = detector.detect(static_cast<int>(q), kfs, poses, path);
    if (!loop) continue;
    const Pose truth = kfs[loop->match].T_world_imu.inverse() * kfs[loop->query].T_world_imu;
    const Pose err = truth.inverse() * loop->T_match_query;
    const bool wrong = err.translation().norm() > 0.5 || so3::log(Mat3(err.linear())).norm() > 2.0 * kDeg;
    run.wrong += wrong;
    if (loop->source == LoopSource::ScanContext) ++run.accepted_scan_context;
  }
  run.counters = detector.counters();
  return run;
}

TEST(LoopClosure, DistanceCandidatesAfterModerateDriftAreVerifiedAndRight) {
  const auto& kfs = test_sim::campusLoop().keyframes;
  const std::vector<Pose> poses = drifted(kfs, 0.001, 0.01);
  const double end_drift = (poses.back().translation() - kfs.back().T_world_imu.translation()).norm();
  ASSERT_GT(end_drift, 1.5);
  ASSERT_LT(end_drift, 10.0);
  LoopClosureParams params;
  params.scan_context = false;
  const LoopRun run = detectAll(poses, params);
  EXPECT_GE(run.counters.accepted, 5u);
  EXPECT_EQ(run.wrong, 0);
  EXPECT_EQ(run.counters.scan_context_candidates, 0u);
}

TEST(LoopClosure, ScanContextFindsLoopsBeyondTheSearchRadius) {
  // The estimate wanders 25 m off over the middle of this 120 m loop: nothing is near the
  // start any more (distance candidates are wrong places), Scan Context still recognizes it.
  const auto& kfs = test_sim::campusLoop().keyframes;
  const std::vector<Pose> poses = wandered(kfs, Vec3(20.0, 15.0, 0.0), 0.1);
  const double end_drift = (poses.back().translation() - kfs.back().T_world_imu.translation()).norm();
  ASSERT_GT(end_drift, 20.0);
  // 21 % of the path is beyond what the plausibility check allows a real odometry (5 %):
  // widened here, so that this short loop can exceed the search radius.
  LoopClosureParams params;
  params.correction_per_metre = 0.3;
  const LoopRun run = detectAll(poses, params);
  EXPECT_GE(run.accepted_scan_context, 2);
  EXPECT_EQ(run.counters.accepted, static_cast<std::size_t>(run.accepted_scan_context));
  EXPECT_GT(run.counters.distance_candidates, 10u);  // all rejected
  EXPECT_EQ(run.wrong, 0);
}

TEST(LoopClosure, ImplausibleCorrectionsAreRejected) {
  // The same loops with the default bound: the implied 25 m correction after 120 m is
  // rejected, whatever the registration says.
  const auto& kfs = test_sim::campusLoop().keyframes;
  const std::vector<Pose> poses = wandered(kfs, Vec3(20.0, 15.0, 0.0), 0.1);
  LoopDetector detector;
  const std::vector<double> path = pathLengths(poses);
  for (std::size_t q = 0; q < kfs.size(); ++q) detector.addKeyframe(kfs[q]);
  const int query = static_cast<int>(kfs.size()) - 1;
  int scan_context = 0;
  for (const LoopCandidate& c : detector.findCandidates(query, kfs, poses)) {
    if (c.source != LoopSource::ScanContext) continue;
    ++scan_context;
    LoopRejection why{};
    EXPECT_FALSE(detector.verify(c, kfs, poses, path, &why));
    EXPECT_EQ(why, LoopRejection::Implausible);
  }
  EXPECT_EQ(scan_context, 1);
}

/// The drifting keyframes through GlobalGraph (loops on, every keyframe), each correction
/// applied as LidarInertialOdometry::correctKeyframes does.
struct GraphRun {
  std::vector<Pose> poses;
  GraphCounters counters;
  std::size_t edges = 0;
};

/// Loops on and searched at every keyframe, GPS off.
Config loopsAtEveryKeyframe() {
  Config config;
  config.gps.enable = false;
  config.loop.frequency = 0.0;
  return config;
}

GraphRun runGraph(const std::vector<Pose>& odom) {
  const auto& sim = test_sim::campusLoop();
  GlobalGraph graph(loopsAtEveryKeyframe());
  std::vector<odometry::Keyframe> seen;
  Pose correction = Pose::Identity();
  for (std::size_t i = 0; i < sim.keyframes.size(); ++i) {
    odometry::Keyframe kf = sim.keyframes[i];
    kf.T_world_imu = correction * odom[i];
    kf.T_world_lidar = kf.T_world_imu * sim.T_imu_lidar;
    seen.push_back(kf);
    if (graph.update(seen)) {
      correction = graph.poses().back() * odom[i].inverse();
      for (std::size_t j = 0; j < seen.size(); ++j) {
        seen[j].T_world_imu = graph.poses()[j];
        seen[j].T_world_lidar = seen[j].T_world_imu * sim.T_imu_lidar;
      }
    }
  }
  return {graph.poses(), graph.counters(), graph.exportGraph().edges.size()};
}

TEST(LoopClosure, GlobalGraphClosesTheLoopDeterministically) {
  const auto& kfs = test_sim::campusLoop().keyframes;
  const std::vector<Pose> odom = drifted(kfs, 0.001, 0.01);
  const GraphRun run = runGraph(odom);
  const Vec3 truth_end = kfs.back().T_world_imu.translation();
  const double before = (odom.back().translation() - truth_end).norm();
  const double after = (run.poses.back().translation() - truth_end).norm();
  EXPECT_GT(run.counters.loops.accepted, 5u);
  EXPECT_LT(after, 0.1 * before);
  EXPECT_LT(run.counters.corrections, run.counters.loops.accepted);  // small moves kept
  EXPECT_EQ(run.edges, kfs.size() - 1 + run.counters.loops.accepted);
  const GraphRun again = runGraph(odom);
  ASSERT_EQ(again.poses.size(), run.poses.size());
  for (std::size_t i = 0; i < run.poses.size(); ++i)
    ASSERT_TRUE(again.poses[i].matrix() == run.poses[i].matrix()) << "keyframe " << i;
}

TEST(LoopClosure, LoopsThatAgreeWithTheGraphWaitForTheNextSolve) {
  // Odometry without drift: every loop agrees with the chain to within the correction
  // thresholds, so none triggers a re-solve; solvePending() takes them all in one.
  const auto& sim = test_sim::campusLoop();
  GlobalGraph graph(loopsAtEveryKeyframe());
  std::vector<odometry::Keyframe> seen;
  for (const odometry::Keyframe& kf : sim.keyframes) {
    seen.push_back(kf);
    EXPECT_FALSE(graph.update(seen));
  }
  const GraphCounters c = graph.counters();
  EXPECT_GT(c.loops.accepted, 5u);
  EXPECT_EQ(c.loops_agreeing, c.loops.accepted);
  EXPECT_EQ(c.solves, 0u);
  EXPECT_FALSE(graph.solvePending());  // solved, nothing moved beyond the thresholds
  EXPECT_EQ(graph.counters().solves, 1u);
  EXPECT_FALSE(graph.solvePending());  // nothing left
  EXPECT_EQ(graph.counters().solves, 1u);
  // With drift the first loops disagree and are solved at once (GlobalGraphClosesTheLoop...).
  const GraphRun drifting = runGraph(drifted(sim.keyframes, 0.001, 0.01));
  EXPECT_GT(drifting.counters.solves, 0u);
  EXPECT_LT(drifting.counters.loops_agreeing, drifting.counters.loops.accepted);
}

}  // namespace
}  // namespace liosam::graph
