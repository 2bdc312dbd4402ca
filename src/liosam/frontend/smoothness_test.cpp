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
  EXPECT_FLOAT_EQ(c[10], 1.f);  // sees the kink at the edge of its window: (-1)^2
  EXPECT_FLOAT_EQ(c[9], 0.f);
}

TEST(RingCurvature, RingsAreClosedLoops) {
  std::vector<float> ranges(30, 10.f);
  ranges[0] = 9.f;
  const std::vector<float> c = ringCurvature(ring(ranges));
  EXPECT_FLOAT_EQ(c[0], 100.f);   // its window wraps to the end of the ring
  EXPECT_FLOAT_EQ(c[25], 1.f);    // ... and the end's window wraps to it
  EXPECT_FLOAT_EQ(c[24], 0.f);
  EXPECT_FLOAT_EQ(ringCurvature(ring(std::vector<float>(10, 5.f)))[5], -1.f);  // < 11 points
}

TEST(UnreliablePoints, MarksTheOccludedSideOfADepthJump) {
  std::vector<float> ranges(40, 5.f);
  for (int i = 20; i < 40; ++i) ranges[i] = 8.f;  // background from index 20 to the end
  const std::vector<std::uint8_t> bad = unreliablePoints(ring(ranges));
  for (int i = 0; i < 20; ++i) EXPECT_EQ(bad[i], 0) << i;    // foreground is fine
  for (int i = 20; i <= 25; ++i) EXPECT_EQ(bad[i], 1) << i;  // 6 points behind the jump
  for (int i = 26; i < 34; ++i) EXPECT_EQ(bad[i], 0) << i;
  for (int i = 34; i < 40; ++i) EXPECT_EQ(bad[i], 1) << i;   // behind the wrap-around jump
  EXPECT_EQ(unreliablePoints(ring(std::vector<float>(10, 5.f)))[5], 1);  // ring too short
}

TEST(RingCurvature, WindowsStopAtColumnGaps) {
  ProjectedScan scan = ring(std::vector<float>(30, 10.f));
  for (int i = 15; i < 30; ++i) {  // sky between columns 14 and 30 (and after 44)
    scan.points[i].column += 15;
    scan.points[i].range = 30.f;
  }
  scan.columns = 60;
  const std::vector<float> c = ringCurvature(scan);
  EXPECT_FLOAT_EQ(c[14], -1.f);  // next to the gap: no window
  EXPECT_FLOAT_EQ(c[15], -1.f);
  EXPECT_FLOAT_EQ(c[13], 0.f);   // +-1 point, not the 30 m run beyond the gap
  EXPECT_FLOAT_EQ(c[20], 0.f);
  scan.points[12].range = 9.f;   // a kink 1 point from the gap, seen by a scaled +-1 window
  EXPECT_FLOAT_EQ(ringCurvature(scan)[13], 25.f);  // ((10 + 9 - 2 * 10) * 5)^2
}

TEST(UnreliablePoints, TheOcclusionMarkStaysBehindTheNearSurface) {
  // A steep surface receding before a jump to the foreground: the 6-point mark of the
  // first step must not reach the foreground points.
  std::vector<float> ranges(40, 10.f);
  ranges[17] = 11.f;
  ranges[18] = 12.f;
  ranges[19] = 13.f;  // 16 -> 19 recede; 20 on is the foreground at 10 m again
  const std::vector<std::uint8_t> bad = unreliablePoints(ring(ranges));
  for (int i = 17; i <= 19; ++i) EXPECT_EQ(bad[i], 1) << i;
  for (int i = 20; i <= 23; ++i) EXPECT_EQ(bad[i], 0) << i;
}

TEST(UnreliablePoints, MarksScatteredReturns) {
  std::vector<float> ranges(40, 10.f);
  for (int i = 10; i < 20; i += 2) ranges[i] = 11.f;  // foliage: in, out, in, out
  const std::vector<std::uint8_t> bad = unreliablePoints(ring(ranges));
  EXPECT_EQ(bad[13], 1);
  EXPECT_EQ(bad[35], 0);
  std::vector<float> pole(40, 10.f);
  pole[20] = pole[21] = 5.f;  // one object in front: one reversal only
  EXPECT_EQ(unreliablePoints(ring(pole))[20], 0);
}

TEST(UnreliablePoints, TheOcclusionMarkFollowsAFarSurfaceSlopingTowardsTheSensor) {
  // A trunk (10 m, from index 20) in front of a wall whose range falls towards it: the
  // wall points before the jump are less than occlusion_depth behind the trunk, yet on the
  // occluded side of it.
  std::vector<float> ranges(40, 10.f);
  // The wall: 9.4 m at 0 to 10.35 m at 19.
  for (int i = 0; i < 20; ++i) ranges[i] = 10.35f - 0.05f * static_cast<float>(19 - i);
  const std::vector<std::uint8_t> bad = unreliablePoints(ring(ranges));
  for (int i = 14; i <= 19; ++i) EXPECT_EQ(bad[i], 1) << i;  // 19 is 0.35 m behind, 14 0.1 m
  EXPECT_EQ(bad[13], 0);
  for (int i = 20; i < 26; ++i) EXPECT_EQ(bad[i], 0) << i;
}

TEST(UnreliablePoints, ASurfaceNextToFoliageIsNotScattered) {
  std::vector<float> ranges(40, 10.f);
  for (int i = 20; i < 40; ++i) ranges[i] = i % 2 == 0 ? 30.f : 31.f;  // foliage behind 20..39
  const std::vector<std::uint8_t> bad = unreliablePoints(ring(ranges));
  EXPECT_EQ(bad[25], 1);
  for (int i = 3; i < 20; ++i) EXPECT_EQ(bad[i], 0) << i;  // the silhouette point 19 too
}

TEST(SmoothnessPeaks, OnlyTheSharpestPointOfASurfacePieceWindow) {
  std::vector<float> ranges(60, 10.f);
  for (int i = 30; i < 60; ++i) ranges[i] = 20.f;  // silhouettes at 29 / 30 and 59 / 0
  ranges[15] = 9.8f;                                // a kink at 15 (0.2 m: same surface)
  const ProjectedScan scan = ring(ranges);
  const std::vector<float> c = ringCurvature(scan);
  const Ring whole{0, 60};
  const auto peak = [&](int i) { return smoothnessPeak(scan, whole, c, i); };
  EXPECT_TRUE(peak(15));
  for (int i : {14, 16, 20}) EXPECT_FALSE(peak(i)) << i;  // they see the kink
  EXPECT_TRUE(peak(29));  // near side of the jump: sharpest of 24..29
  for (int i = 25; i < 29; ++i) EXPECT_FALSE(peak(i)) << i;
  EXPECT_TRUE(peak(30));  // the far side is another surface piece
  EXPECT_TRUE(peak(45));  // flat: no sharper neighbour (ties stay peaks)
}

TEST(UnreliablePoints, IgnoresJumpsAcrossWideColumnGaps) {
  std::vector<float> ranges(40, 5.f);
  for (int i = 20; i < 40; ++i) ranges[i] = 8.f;
  const std::vector<std::uint8_t> bad = unreliablePoints(ring(ranges, 10));
  for (int i = 0; i < 40; ++i) EXPECT_EQ(bad[i], 0) << i;
}

TEST(UnreliablePoints, MarksBeamsNearlyParallelToTheSurface) {
  std::vector<float> ranges(40);
  for (int i = 0; i < 40; ++i) ranges[i] = 10.f + 0.3f * i;
  const std::vector<std::uint8_t> bad = unreliablePoints(ring(ranges));
  EXPECT_EQ(bad[10], 1);  // 0.3 > 0.02 * 13
  for (int i = 0; i < 40; ++i) ranges[i] = 10.f + 0.1f * i;
  EXPECT_EQ(unreliablePoints(ring(ranges))[10], 0);
}

/// Two rings of 40 points: `lower` then `upper`, same columns, given as points.
ProjectedScan twoRings(const std::vector<Eigen::Vector3f>& lower,
                       const std::vector<Eigen::Vector3f>& upper) {
  ProjectedScan scan;
  scan.rows = 2;
  scan.columns = 40;
  for (const auto* row : {&lower, &upper}) {
    scan.row_begin.push_back(static_cast<int>(scan.points.size()));
    for (std::size_t i = 0; i < row->size(); ++i) {
      ProjectedPoint p;
      p.xyz = (*row)[i];
      p.range = p.xyz.norm();
      p.column = static_cast<int>(i);
      scan.points.push_back(p);
    }
  }
  scan.row_begin.push_back(static_cast<int>(scan.points.size()));
  return scan;
}

TEST(GrazingPoints, DistantGroundGrazesAWallDoesNot) {
  // Columns 1 deg apart around +x; the sensor 1.3 m above flat ground.
  const auto ray = [](int column, double elevation_deg, double range) {
    const double az = (column - 20) * M_PI / 180.0, el = elevation_deg * M_PI / 180.0;
    return Eigen::Vector3f(static_cast<float>(range * std::cos(el) * std::cos(az)),
                           static_cast<float>(range * std::cos(el) * std::sin(az)),
                           static_cast<float>(range * std::sin(el)));
  };
  std::vector<Eigen::Vector3f> ground_near, ground_far, wall_low, wall_high;
  for (int c = 0; c < 40; ++c) {
    ground_near.push_back(ray(c, -5.0, 1.3 / std::sin(5.0 * M_PI / 180.0)));  // 15 m
    ground_far.push_back(ray(c, -3.0, 1.3 / std::sin(3.0 * M_PI / 180.0)));   // 25 m
    const double az = (c - 20) * M_PI / 180.0;  // a wall x = 10 facing the sensor
    wall_low.push_back(ray(c, -1.0, 10.0 / std::cos(az) / std::cos(M_PI / 180.0)));
    wall_high.push_back(ray(c, 1.0, 10.0 / std::cos(az) / std::cos(M_PI / 180.0)));
  }
  const std::vector<std::uint8_t> ground = grazingPoints(twoRings(ground_near, ground_far));
  for (std::size_t i = 0; i < ground.size(); ++i) EXPECT_EQ(ground[i], 1) << i;
  const std::vector<std::uint8_t> wall = grazingPoints(twoRings(wall_low, wall_high));
  for (std::size_t i = 0; i < wall.size(); ++i) EXPECT_EQ(wall[i], 0) << i;
}

TEST(GrazingPoints, TheFartherOfTwoRingNeighboursAlongTheBeamGrazes) {
  ProjectedScan scan = ring({10.f, 10.f, 14.f, 14.f, 14.f, 14.f, 14.f, 14.f, 14.f, 14.f, 14.f});
  for (auto& p : scan.points) {  // all along +x at slightly different azimuths
    const double az = p.column * 1e-3;
    p.xyz = Eigen::Vector3f(static_cast<float>(p.range * std::cos(az)),
                            static_cast<float>(p.range * std::sin(az)), 0.f);
  }
  const std::vector<std::uint8_t> g = grazingPoints(scan);
  EXPECT_EQ(g[1], 0);  // the silhouette in front
  EXPECT_EQ(g[2], 1);  // the point behind it, seen along the beam
}

}  // namespace
}  // namespace liosam::frontend
