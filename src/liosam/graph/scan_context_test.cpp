#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "liosam/graph/scan_context.hpp"
#include "liosam/graph/sim_keyframes.hpp"

namespace liosam::graph {
namespace {

constexpr double kDeg = M_PI / 180.0;

ScanContext descriptorOf(const odometry::Keyframe& kf) {
  return makeScanContext(kf.cloud, kf.T_world_lidar.linear());
}

TEST(ScanContext, TheSamePlaceTurnedGivesDistanceNearZeroAndTheYaw) {
  const auto& sim = test_sim::campusLoop();
  const odometry::Keyframe& kf = sim.keyframes.at(10);
  const ScanContext a = descriptorOf(kf);
  for (double yaw_deg : {47.0, -120.0, 180.0}) {
    // The same sweep from a sensor turned by `yaw` about its vertical axis.
    const Mat3 Rz = Eigen::AngleAxisd(yaw_deg * kDeg, Vec3::UnitZ()).toRotationMatrix();
    registration::PointCloud turned;
    for (const auto& p : kf.cloud) turned.push_back((Rz.transpose() * p.cast<double>()).cast<float>());
    const ScanContext b = makeScanContext(turned, kf.T_world_lidar.linear() * Rz);
    const ScanContextMatch m = compareScanContexts(b, a);
    EXPECT_LT(m.distance, 0.1) << yaw_deg;
    double err = m.yaw - yaw_deg * kDeg;
    err = std::atan2(std::sin(err), std::cos(err));
    EXPECT_LT(std::abs(err), 6.0 * kDeg) << yaw_deg;  // one sector
  }
  EXPECT_NEAR(a.ring_key.sum(), a.bins.sum() / a.bins.cols(), 1e-3);
}

TEST(ScanContext, RevisitMatchesAndDistantPlacesDoNot) {
  const auto& sim = test_sim::campusLoop();
  const auto& kfs = sim.keyframes;
  ScanContextDatabase db;
  std::vector<ScanContext> descriptors;
  for (const auto& kf : kfs) {
    descriptors.push_back(descriptorOf(kf));
    db.add(descriptors.back(), kf.t);
  }
  // The last keyframe is back at the start (0.75 m from keyframe 0): its best match is there.
  const int query = static_cast<int>(kfs.size()) - 1;
  const auto m = db.query(descriptors.back(), kfs.back().t);
  ASSERT_TRUE(m);
  const Pose rel = kfs[m->index].T_world_lidar.inverse() * kfs[query].T_world_lidar;
  EXPECT_LT(rel.translation().norm(), 3.0);
  const double true_yaw = std::atan2(rel.linear()(1, 0), rel.linear()(0, 0));
  EXPECT_LT(std::abs(std::remainder(m->yaw - true_yaw, 2 * M_PI)), 6.0 * kDeg);
  // Keyframes more than 30 m apart are never below the threshold.
  std::vector<double> far;
  for (std::size_t i = 0; i < kfs.size(); i += 3)
    for (std::size_t j = i + 3; j < kfs.size(); j += 3)
      if ((kfs[i].T_world_lidar.translation() - kfs[j].T_world_lidar.translation()).norm() > 30.0)
        far.push_back(compareScanContexts(descriptors[j], descriptors[i]).distance);
  ASSERT_GT(far.size(), 100u);
  EXPECT_GT(*std::min_element(far.begin(), far.end()), db.params().distance_threshold);
}

TEST(ScanContextDatabase, ExcludesRecentKeyframes) {
  const auto& kfs = test_sim::campusLoop().keyframes;
  ScanContextDatabase db;
  for (int i = 0; i < 5; ++i) db.add(descriptorOf(kfs[i]), kfs[i].t);
  EXPECT_FALSE(db.query(descriptorOf(kfs[4]), kfs[4].t));  // all within 30 s
  EXPECT_TRUE(db.query(descriptorOf(kfs[4]), kfs[4].t + 100.0));
}

}  // namespace
}  // namespace liosam::graph
