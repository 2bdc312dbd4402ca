// LidarInertialOdometry on short simulated recordings (sim_run.hpp), against the truth.
#include <gtest/gtest.h>

#include "liosam/odometry/sim_run.hpp"

namespace liosam::odometry {
namespace {

// The drive starts still, then accelerates at ~2 m/s^2 on an open road whose first scans
// match mostly ground: the first seconds of motion are registered against a map of one
// scan. Plane matches to single lidar rings made the pose slide along the road by 0.5 m
// there and the estimator diverge (drift ~5 % over 40 s; 10 m off the truth after these
// 7 s). Measured since: at most 0.084 m. Cost: ~4 s.
TEST(OdometrySim, DriveStartOfMotionStaysOnTheTruth) {
  sim::ScenarioOptions options;
  options.name = "drive";
  options.duration = 7.0;
  const test::SimRun run = test::runScenario(options);
  ASSERT_GT(run.scans.size(), 55u);
  EXPECT_EQ(run.counters.reinitializations, 0u);
  EXPECT_GT(run.scans.back().true_velocity.norm(), 5.0);  // the test covers real motion
  EXPECT_LT(run.maxPositionError(), 0.2);
}

}  // namespace
}  // namespace liosam::odometry
