// Loop verification's weak-translation test on the registration's synthetic scenes: a street
// (every translation measured) and a corridor (nothing along its axis).
#include <gtest/gtest.h>

#include "liosam/graph/loop_closure.hpp"
#include "liosam/registration/test_scene.hpp"

namespace liosam::graph {
namespace {

namespace scene = registration::test_scene;

odometry::Keyframe keyframeAt(const scene::Scene& world, int id, double t, double x) {
  odometry::Keyframe kf;
  kf.id = id;
  kf.t = t;
  kf.T_world_imu = scene::poseAlong(x);  // the lidar is the IMU here
  kf.T_world_lidar = kf.T_world_imu;
  const scene::Features features = scene::scan(world, kf.T_world_lidar, 100 + static_cast<std::uint32_t>(id));
  kf.edges = features.edges;
  kf.planes = features.planes;
  return kf;
}

struct Verified {
  std::optional<LoopConstraint> loop;
  LoopRejection reason{};
  Pose truth = Pose::Identity();  // T_match_query
};

/// Keyframes every metre along x = 0..24 (t = 0..24 s), then a revisit at x = 12.6 after
/// 100 s whose estimate is 0.3 m off along the axis and 0.1 m across it; its candidate is
/// keyframe 12.
Verified verifyRevisit(const scene::Scene& world) {
  std::vector<odometry::Keyframe> keyframes;
  std::vector<Pose> poses;
  std::vector<double> path;
  for (int i = 0; i <= 24; ++i) {
    keyframes.push_back(keyframeAt(world, i, i, i));
    poses.push_back(keyframes.back().T_world_imu);
    path.push_back(i);
  }
  const int query = static_cast<int>(keyframes.size());
  keyframes.push_back(keyframeAt(world, query, 124.0, 12.6));
  Pose estimate = keyframes.back().T_world_imu;
  estimate.translation() += Vec3(0.3, 0.1, 0.0);
  poses.push_back(estimate);
  path.push_back(150.0);
  LoopClosureParams params;
  params.scan_context = false;
  const LoopDetector detector(params);
  Verified out;
  out.loop = detector.verify({LoopSource::Distance, query, 12, estimate}, keyframes, poses, path, &out.reason);
  out.truth = keyframes[12].T_world_imu.inverse() * keyframes.back().T_world_imu;
  return out;
}

TEST(LoopVerification, AStreetRevisitIsAcceptedAndRight) {
  const Verified v = verifyRevisit(scene::street());
  ASSERT_TRUE(v.loop) << toString(v.reason);
  EXPECT_LT((v.loop->T_match_query.translation() - v.truth.translation()).norm(), 0.02);
}

TEST(LoopVerification, ACorridorRevisitIsRejectedForItsUnmeasuredAxis) {
  const Verified v = verifyRevisit(scene::corridor());
  EXPECT_FALSE(v.loop);
  EXPECT_EQ(v.reason, LoopRejection::WeakTranslation);
}

}  // namespace
}  // namespace liosam::graph
