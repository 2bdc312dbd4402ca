#include "liosam/node/keyframe_store.hpp"

#include <gtest/gtest.h>

namespace liosam::node {
namespace {

Pose translation(double x, double y) {
  Pose T = Pose::Identity();
  T.translation() = Vec3(x, y, 0.0);
  return T;
}

odometry::Keyframe keyframe(int id, const Pose& T_world_imu, const Pose& T_imu_lidar) {
  odometry::Keyframe kf;
  kf.id = id;
  kf.t = 10.0 + id;
  kf.T_world_imu = T_world_imu;
  kf.T_world_lidar = T_world_imu * T_imu_lidar;
  kf.cloud.resize(3);
  return kf;
}

TEST(KeyframeStore, KeyframesSitAtTheGraphPosesWithTheirLidarMount) {
  const Pose T_imu_lidar = translation(0.0, 0.3);
  const std::vector<odometry::Keyframe> kfs = {keyframe(0, translation(0, 0), T_imu_lidar),
                                               keyframe(1, translation(1, 0), T_imu_lidar)};
  KeyframeStore store;
  ASSERT_TRUE(store.update(kfs, {translation(0, 0), translation(1, 0)}));
  EXPECT_EQ(store.version(), 1u);
  EXPECT_FALSE(store.update(kfs, {translation(0, 0), translation(1, 0)}));  // nothing new
  const KeyframeSnapshot before = store.snapshot();

  // A loop correction moves keyframe 1 in the graph; the odometry's own pose is older.
  ASSERT_TRUE(store.update(kfs, {translation(0, 0), translation(0.5, 2.0)}));
  const KeyframeSnapshot after = store.snapshot();
  ASSERT_EQ(after.size(), 2u);
  EXPECT_TRUE(after[1].T_world_imu.isApprox(translation(0.5, 2.0)));
  EXPECT_TRUE(after[1].T_world_lidar.isApprox(translation(0.5, 2.3)));
  EXPECT_EQ(after[1].clouds, before[1].clouds);  // clouds are shared, not copied again
  EXPECT_EQ(after[1].t, 11.0);
}

TEST(KeyframeStore, PosesMustMatchTheKeyframes) {
  const std::vector<odometry::Keyframe> kfs = {keyframe(0, translation(2, 3), Pose::Identity())};
  KeyframeStore store;
  EXPECT_THROW(store.update(kfs, {}), std::invalid_argument);
  EXPECT_EQ(store.version(), 0u);
}

}  // namespace
}  // namespace liosam::node
