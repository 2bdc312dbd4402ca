#include "liosam/frontend/smoothness.hpp"

#include <gtest/gtest.h>

namespace liosam::frontend {
namespace {

/// One ring with the given ranges at consecutive columns (optional column step).
ProjectedScan ring(const std::vector<float>& ranges, int column_step = 1) {
  ProjectedScan scan;
  scan.rows = 1;
  scan.columns = static_cast<int>(ranges.size()) * column_step;
  for (std::size_t i = 0; i < ranges.size(); ++i) {
    ProjectedPoint p;
    p.range = ranges[i];
    p.xyz = Eigen::Vector3f(ranges[i], 0.f, 0.f);
    p.column = static_cast<int>(i) * column_step;
    scan.points.push_back(p);
  }
  scan.row_begin = {0, static_cast<int>(ranges.size())};
  return scan;
}

TEST(RingCurvature, ZeroOnConstantRangeAndLargeAtAKink) {
  std::vector<float> ranges(30, 10.f);
  EXPECT_FLOAT_EQ(ringCurvature(ring(ranges))[15], 0.f);
  ranges[15] = 9.f;  // a point 1 m closer than its neighbours: (10 * 1)^2
  const std::vector<float> c = ringCurvature(ring(ranges));
  EXPECT_FLOAT_EQ(c[15], 100.f);
  EXPECT_FLOAT_EQ(c[4], -1.f);   // no full window
  EXPECT_FLOAT_EQ(c[25], -1.f);
  EXPECT_FLOAT_EQ(c[10], 1.f);   // sees the kink at the edge of its window: (-1)^2
}

TEST(UnreliablePoints, MarksTheOccludedSideOfADepthJump) {
  std::vector<float> ranges(40, 5.f);
  for (int i = 20; i < 40; ++i) ranges[i] = 8.f;  // background from index 20 on
  const std::vector<std::uint8_t> bad = unreliablePoints(ring(ranges));
  for (int i = 5; i < 20; ++i) EXPECT_EQ(bad[i], 0) << i;   // foreground is fine
  for (int i = 20; i <= 25; ++i) EXPECT_EQ(bad[i], 1) << i;  // 6 points behind the jump
  for (int i = 26; i < 35; ++i) EXPECT_EQ(bad[i], 0) << i;
  for (int i : {0, 4, 35, 39}) EXPECT_EQ(bad[i], 1) << i;   // ring ends
}

TEST(UnreliablePoints, IgnoresJumpsAcrossWideColumnGaps) {
  std::vector<float> ranges(40, 5.f);
  for (int i = 20; i < 40; ++i) ranges[i] = 8.f;
  const std::vector<std::uint8_t> bad = unreliablePoints(ring(ranges, 10));
  for (int i = 5; i < 35; ++i) EXPECT_EQ(bad[i], 0) << i;
}

TEST(UnreliablePoints, MarksBeamsNearlyParallelToTheSurface) {
  std::vector<float> ranges(40);
  for (int i = 0; i < 40; ++i) ranges[i] = 10.f + 0.3f * i;
  const std::vector<std::uint8_t> bad = unreliablePoints(ring(ranges));
  EXPECT_EQ(bad[10], 1);  // 0.3 > 0.02 * 13
  for (int i = 0; i < 40; ++i) ranges[i] = 10.f + 0.1f * i;
  EXPECT_EQ(unreliablePoints(ring(ranges))[10], 0);
}

}  // namespace
}  // namespace liosam::frontend
