#include "liosam/frontend/projection.hpp"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

namespace liosam::frontend {
namespace {

LidarPoint point(float x, float y, float z, int ring, float time = 0.f) {
  LidarPoint p;
  p.x = x;
  p.y = y;
  p.z = z;
  p.ring = ring;
  p.time = time;
  return p;
}

TEST(AzimuthColumn, CentredBehindTheSensorAndGrowsCounterClockwise) {
  EXPECT_EQ(azimuthColumn(1.0, 0.0, 1800), 900);   // ahead
  EXPECT_EQ(azimuthColumn(0.0, 1.0, 1800), 1350);  // left
  EXPECT_EQ(azimuthColumn(0.0, -1.0, 1800), 450);  // right
  EXPECT_EQ(azimuthColumn(-1.0, -1e-9, 1800), 0);  // behind, either side
  EXPECT_EQ(azimuthColumn(-1.0, 1e-9, 1800), 0);
  const double half_column = M_PI / 1800;
  EXPECT_EQ(azimuthColumn(std::cos(0.9 * half_column), std::sin(0.9 * half_column), 1800), 900);
  EXPECT_EQ(azimuthColumn(std::cos(1.1 * half_column), std::sin(1.1 * half_column), 1800), 901);
}

TEST(ProjectToRangeImage, KeepsTheClosestPointPerCellSortedByColumn) {
  LidarConfig lidar;
  lidar.n_scan = 2;
  lidar.horizon_scan = 4;
  const std::vector<LidarPoint> points = {
      point(5.f, 0.1f, 0.f, 1, 0.02f),  // row 1, column 2
      point(3.f, 0.1f, 0.f, 1, 0.03f),  // same cell, closer: wins
      point(-2.f, -0.1f, 0.f, 0),       // row 0, column 0
      point(0.f, 4.f, 0.f, 1),          // row 1, column 3
      point(0.f, 2.f, 0.f, 1),          // same cell, closer: wins
  };
  ProjectionCounts counts;
  const ProjectedScan scan = projectToRangeImage(points, lidar, &counts);
  ASSERT_EQ(scan.rows, 2);
  ASSERT_EQ(scan.row_begin, (std::vector<int>{0, 1, 3}));
  EXPECT_EQ(scan.points[0].column, 0);
  EXPECT_EQ(scan.points[1].column, 2);
  EXPECT_FLOAT_EQ(scan.points[1].xyz.x(), 3.f);
  EXPECT_FLOAT_EQ(scan.points[1].time, 0.03f);
  EXPECT_EQ(scan.points[2].column, 3);
  EXPECT_FLOAT_EQ(scan.points[2].range, 2.f);
  EXPECT_EQ(counts.cell_conflicts, 2u);
}

TEST(ProjectToRangeImage, FiltersRangeRingsAndInvalidPoints) {
  LidarConfig lidar;
  lidar.n_scan = 4;
  lidar.horizon_scan = 360;
  lidar.downsample_rate = 2;
  lidar.min_range = 1.0;
  lidar.max_range = 50.0;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const std::vector<LidarPoint> points = {
      point(5.f, 0.f, 0.f, 0), point(5.f, 0.f, 0.f, 2),   // kept, rows 0 and 1
      point(5.f, 0.f, 0.f, 1),                              // odd ring: skipped
      point(0.5f, 0.f, 0.f, 0), point(60.f, 0.f, 0.f, 2),  // out of range
      point(nan, 0.f, 0.f, 0), point(5.f, 0.f, 0.f, 4),    // invalid, ring >= n_scan
      point(5.f, 0.f, 0.f, -1), point(5.f, 1.f, 0.f, 0, nan)};
  ProjectionCounts counts;
  const ProjectedScan scan = projectToRangeImage(points, lidar, &counts);
  EXPECT_EQ(scan.rows, 2);
  EXPECT_EQ(scan.points.size(), 2u);
  EXPECT_EQ(counts.skipped_ring, 1u);
  EXPECT_EQ(counts.out_of_range, 2u);
  EXPECT_EQ(counts.invalid, 4u);
  EXPECT_EQ(counts.cell_conflicts, 0u);
}

}  // namespace
}  // namespace liosam::frontend
