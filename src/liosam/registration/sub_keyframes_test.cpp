#include "liosam/registration/sub_keyframes.hpp"

#include <stdexcept>

#include <gtest/gtest.h>

namespace liosam::registration {
namespace {

SubKeyframeParams params(int recent, double density, double radius) {
  SubKeyframeParams p;
  p.recent = recent;
  p.density = density;
  p.radius = radius;
  return p;
}

TEST(SubKeyframeIndex, RecentOnesAndTheOldestOfEachCellWithinTheRadius) {
  SubKeyframeIndex index(params(3, 2.0, 10.0));
  // A sensor turning on the spot (ids 0-5 in one 2 m cell), then moving away along x.
  for (int id = 0; id < 6; ++id) index.add(id, Eigen::Vector3d(0.5, 0.5, 0.0));
  for (int id = 6; id < 20; ++id) index.add(id, Eigen::Vector3d(id - 5.0, 0.5, 0.0));
  // At x = 14: the 3 newest (17-19), and per cell its first keyframe if within 10 m: cells
  // [4,6) ... [14,16) start with 9, 11, 13, 15, 17, 19 (7, in [2,4), is 12 m away).
  EXPECT_EQ(index.around(Eigen::Vector3d(14.0, 0.5, 0.0)),
            (std::vector<int>{9, 11, 13, 15, 17, 18, 19}));
  // Back at the start: keyframe 0 represents the first cell (not 1-6, all in it), then the
  // cells up to x = 10.5 and the 3 newest.
  EXPECT_EQ(index.around(Eigen::Vector3d(0.5, 0.5, 0.0)),
            (std::vector<int>{0, 7, 9, 11, 13, 15, 17, 18, 19}));
}

TEST(SubKeyframeIndex, ZeroRadiusKeepsOnlyTheRecentAndClearForgetsAll) {
  SubKeyframeIndex index(params(2, 2.0, 0.0));
  for (int id = 0; id < 5; ++id) index.add(id, Eigen::Vector3d(10.0 * id, 0.0, 0.0));
  EXPECT_EQ(index.around(Eigen::Vector3d(40.0, 0.0, 0.0)), (std::vector<int>{3, 4}));
  index.clear();
  EXPECT_TRUE(index.around(Eigen::Vector3d::Zero()).empty());
  index.add(0, Eigen::Vector3d::Zero());  // ids start again after clear()
  EXPECT_EQ(index.around(Eigen::Vector3d::Zero()), (std::vector<int>{0}));
}

TEST(SubKeyframeParams, SpatialPartOnlyWithoutLoopClosure) {
  Config config;
  config.mapping.sub_keyframes = 7;
  config.mapping.search_radius = 30.0;
  config.loop.enable = false;
  EXPECT_EQ(subKeyframeParamsFrom(config).radius, 30.0);
  EXPECT_EQ(subKeyframeParamsFrom(config).recent, 7);
  config.loop.enable = true;
  EXPECT_EQ(subKeyframeParamsFrom(config).radius, 0.0);
}

TEST(SubKeyframeIndex, RejectsBadParametersAndIdsOutOfOrder) {
  EXPECT_THROW(SubKeyframeIndex(params(0, 2.0, 50.0)), std::invalid_argument);
  EXPECT_THROW(SubKeyframeIndex(params(25, 0.0, 50.0)), std::invalid_argument);
  EXPECT_THROW(SubKeyframeIndex(params(25, 2.0, -1.0)), std::invalid_argument);
  SubKeyframeIndex index;
  index.add(3, Eigen::Vector3d::Zero());
  EXPECT_THROW(index.add(3, Eigen::Vector3d::Zero()), std::invalid_argument);
}

}  // namespace
}  // namespace liosam::registration
