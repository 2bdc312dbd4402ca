#include "liosam/sim/lidar_simulator.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>
#include <vector>

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include "liosam/sim/scenario.hpp"

namespace liosam::sim {
namespace {

Scenario shortScenario(const std::string& name, bool noise_free) {
  ScenarioOptions o;
  o.name = name;
  o.duration = 8.0;
  o.noise_free = noise_free;
  return makeScenario(o);
}

ScanOptions scanOptions(bool noise) {
  ScanOptions s;
  s.seed = 11;
  s.noise = noise;
  return s;
}

// Every point, taken to the world with the true pose at its own time.
std::vector<Vec3> deskew(const Scenario& sc, const LidarScan& scan) {
  std::vector<Vec3> out;
  out.reserve(scan.points.size());
  for (const LidarPoint& p : scan.points) {
    const Pose T = sc.trajectory.pose(scan.stamp + p.time) * sc.T_imu_lidar;
    out.push_back(T * Vec3(p.x, p.y, p.z));
  }
  return out;
}

TEST(SimulateScan, NoiseFreePointsLieOnSurfaces) {
  const Scenario sc = shortScenario("walking", true);
  const double t = sc.start_time + 5.0;  // walking
  const LidarScan scan = simulateScan(sc.world, sc.trajectory, sc.T_imu_lidar, sc.lidar, t, 0,
                                      scanOptions(false));
  ASSERT_GT(scan.points.size(), 10000u);
  EXPECT_TRUE(scan.has_ring);
  EXPECT_TRUE(scan.has_time);
  const std::vector<Vec3> world = deskew(sc, scan);
  int far = 0;
  for (std::size_t i = 0; i < world.size(); i += 7)
    if (sc.world.distanceToSurface(world[i]) > 2e-3) ++far;
  EXPECT_EQ(far, 0);
  for (const LidarPoint& p : scan.points) {
    ASSERT_GE(p.ring, 0);
    ASSERT_LT(p.ring, 16);
    ASSERT_GE(p.time, 0.f);
    ASSERT_LT(p.time, 0.1f);
  }
}

TEST(SimulateScan, DeterministicAndThreadIndependent) {
  const Scenario sc = shortScenario("park", false);
  const double t = sc.start_time + 4.0;
  ScanOptions a = scanOptions(true), b = a;
  b.parallel = false;
  const LidarScan s1 = simulateScan(sc.world, sc.trajectory, sc.T_imu_lidar, sc.lidar, t, 5, a);
  const LidarScan s2 = simulateScan(sc.world, sc.trajectory, sc.T_imu_lidar, sc.lidar, t, 5, b);
  ASSERT_EQ(s1.points.size(), s2.points.size());
  for (std::size_t i = 0; i < s1.points.size(); ++i) {
    ASSERT_EQ(s1.points[i].x, s2.points[i].x);
    ASSERT_EQ(s1.points[i].y, s2.points[i].y);
    ASSERT_EQ(s1.points[i].z, s2.points[i].z);
    ASSERT_EQ(s1.points[i].intensity, s2.points[i].intensity);
  }
  // A different scan index draws different noise.
  const LidarScan s3 = simulateScan(sc.world, sc.trajectory, sc.T_imu_lidar, sc.lidar, t, 6, a);
  ASSERT_FALSE(s3.points.empty());
  EXPECT_NE(s3.points[0].x, s1.points[0].x);
}

// Median distance from the points of `a` to the local surfaces of `b`: the plane through
// the 10 nearest points of `b` within 1 m, used only where those points spread in two
// directions (points of one ring are collinear and fix no plane). Nearest-point distances
// would only measure the ring spacing.
double medianPointToSurface(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  const double cell = 1.0;
  auto key = [](const Vec3& p) {
    const Vec3 c = (p / 1.0).array().floor();
    return (static_cast<std::int64_t>(c.x()) * 73856093) ^
           (static_cast<std::int64_t>(c.y()) * 19349663) ^ (static_cast<std::int64_t>(c.z()) * 83492791);
  };
  std::unordered_map<std::int64_t, std::vector<int>> grid;
  for (int i = 0; i < static_cast<int>(b.size()); ++i) grid[key(b[i])].push_back(i);
  std::vector<double> d;
  std::vector<std::pair<double, int>> near;
  for (std::size_t n = 0; n < a.size(); n += 3) {
    const Vec3& p = a[n];
    near.clear();
    for (int i = -1; i <= 1; ++i)
      for (int j = -1; j <= 1; ++j)
        for (int k = -1; k <= 1; ++k) {
          const auto it = grid.find(key(p + cell * Vec3(i, j, k)));
          if (it == grid.end()) continue;
          for (int q : it->second) {
            const double dist = (b[q] - p).norm();
            if (dist < cell) near.emplace_back(dist, q);
          }
        }
    if (near.size() < 10) continue;
    std::partial_sort(near.begin(), near.begin() + 10, near.end());
    Vec3 mean = Vec3::Zero();
    for (int i = 0; i < 10; ++i) mean += b[near[i].second] / 10.0;
    Mat3 cov = Mat3::Zero();
    for (int i = 0; i < 10; ++i) {
      const Vec3 q = b[near[i].second] - mean;
      cov += q * q.transpose();
    }
    const Eigen::SelfAdjointEigenSolver<Mat3> eig(cov);
    if (eig.eigenvalues()(1) < 10 * 0.05 * 0.05) continue;  // a line, not a surface
    d.push_back(std::abs(eig.eigenvectors().col(0).dot(p - mean)));
  }
  if (d.empty()) return 1e9;
  std::nth_element(d.begin(), d.begin() + d.size() / 2, d.end());
  return d[d.size() / 2];
}

class TwoScans : public ::testing::TestWithParam<const char*> {};

TEST_P(TwoScans, DeskewedWithGroundTruthLandOnTheSameSurfaces) {
  const Scenario sc = shortScenario(GetParam(), false);
  const double t0 = sc.start_time + 4.0;
  const LidarScan a = simulateScan(sc.world, sc.trajectory, sc.T_imu_lidar, sc.lidar, t0, 40,
                                   scanOptions(true));
  const LidarScan b = simulateScan(sc.world, sc.trajectory, sc.T_imu_lidar, sc.lidar, t0 + 1.0,
                                   50, scanOptions(true));
  const std::vector<Vec3> wa = deskew(sc, a), wb = deskew(sc, b);
  const double moved = (sc.trajectory.position(t0 + 1.0) - sc.trajectory.position(t0)).norm();
  EXPECT_GT(moved + 1.0, 1.0);
  EXPECT_LT(medianPointToSurface(wa, wb), 0.05) << GetParam();
  // Without de-skewing (whole scan at the stamp pose) the clouds disagree more.
  std::vector<Vec3> ra, rb;
  for (const LidarPoint& p : a.points)
    ra.push_back(sc.trajectory.pose(a.stamp) * sc.T_imu_lidar * Vec3(p.x, p.y, p.z));
  for (const LidarPoint& p : b.points)
    rb.push_back(sc.trajectory.pose(b.stamp) * sc.T_imu_lidar * Vec3(p.x, p.y, p.z));
  EXPECT_GT(medianPointToSurface(ra, rb), medianPointToSurface(wa, wb)) << GetParam();
}

INSTANTIATE_TEST_SUITE_P(All, TwoScans, ::testing::Values("walking", "drive", "rotation"));

TEST(SimulateScan, OusterLayoutIsRingMajorAndXyziHasNoFields) {
  ScenarioOptions o;
  o.name = "campus";
  o.duration = 5.0;
  o.ouster = true;
  o.lidar_beams = 64;
  const Scenario sc = makeScenario(o);
  ScanOptions so = scanOptions(true);
  const LidarScan scan =
      simulateScan(sc.world, sc.trajectory, sc.T_imu_lidar, sc.lidar, sc.start_time, 0, so);
  ASSERT_GT(scan.points.size(), 20000u);
  for (std::size_t i = 1; i < scan.points.size(); ++i)
    ASSERT_LE(scan.points[i - 1].ring, scan.points[i].ring);
  so.with_ring_time = false;
  const LidarScan bare =
      simulateScan(sc.world, sc.trajectory, sc.T_imu_lidar, sc.lidar, sc.start_time, 0, so);
  EXPECT_FALSE(bare.has_ring);
  EXPECT_FALSE(bare.has_time);
  EXPECT_EQ(bare.points.size(), scan.points.size());
  EXPECT_EQ(bare.points[0].ring, -1);
}

}  // namespace
}  // namespace liosam::sim
