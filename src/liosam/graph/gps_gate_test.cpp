#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "liosam/graph/gps_gate.hpp"

namespace liosam::graph {
namespace {

TEST(GpsGate, AlignmentUncertaintyGrowsWithTheLeverArmOfTheYaw) {
  GpsAlignmentInformation info(false);
  EXPECT_TRUE(std::isinf(info.predictionCovariance(Vec3::Zero())(0, 0)));  // nothing known yet
  info.add(Vec3(-10.0, 0.0, 0.0), Mat3::Identity());
  info.add(Vec3(10.0, 0.0, 0.0), Mat3::Identity());
  // Information: yaw sum x^2 / sigma^2 = 200, u 2 per axis, uncorrelated (the x sum to 0):
  // at (100, 0) the cross-track variance is 100^2 / 200 + 1/2, along track 1/2.
  const Mat3 far = info.predictionCovariance(Vec3(100.0, 0.0, 0.0));
  EXPECT_NEAR(far(1, 1), 50.5, 1e-9);
  EXPECT_NEAR(far(0, 0), 0.5, 1e-9);
  EXPECT_NEAR(far(0, 1), 0.0, 1e-9);
  EXPECT_NEAR(info.predictionCovariance(Vec3::Zero())(1, 1), 0.5, 1e-9);
}

TEST(GpsGate, MahalanobisOverTheUsedRowsOnly) {
  const Mat3 S = Vec3(4.0, 1.0, 1e-12).asDiagonal();
  EXPECT_NEAR(mahalanobis2(Vec3(2.0, 1.0, 100.0), S, 2), 2.0, 1e-12);  // z ignored
  EXPECT_TRUE(std::isinf(mahalanobis2(Vec3(1.0, 0.0, 0.0), Mat3::Zero(), 2)));
  const Mat3 unknown = Mat3::Identity() * std::numeric_limits<double>::infinity();
  EXPECT_EQ(mahalanobis2(Vec3(50.0, 0.0, 0.0), unknown, 2), 0.0);  // nothing to judge by
}

TEST(GpsGate, AllowanceGrowsWithPathAndExtrapolation) {
  GpsGateParams params;
  params.drift_per_metre = 0.02;
  params.accel = 2.0;
  EXPECT_NEAR(gateAllowance(params, 100.0, 0.0)(0, 0), 4.0, 1e-12);  // (2 m)^2
  EXPECT_NEAR(gateAllowance(params, 0.0, 1.0)(1, 1), 1.0, 1e-12);    // (a t^2 / 2)^2
  EXPECT_NEAR(gateAllowance(params, 0.0, 0.0).norm(), 0.0, 1e-15);
}

}  // namespace
}  // namespace liosam::graph
