// The corridor scenario must be geometrically degenerate along the corridor, the others not:
// the translational block of the point-to-plane information matrix of one sweep.
#include <cmath>

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include "liosam/sim/scenario.hpp"

namespace liosam::sim {
namespace {

// Eigenvalues (ascending) of sum n n^T over the surface normals a sweep from time t sees, and
// the direction of the weakest one.
std::pair<Vec3, Vec3> translationInformation(const Scenario& sc, double t) {
  const Pose T = sc.trajectory.pose(t) * sc.T_imu_lidar;
  Mat3 info = Mat3::Zero();
  for (int c = 0; c < sc.lidar.columns; c += 4)
    for (int r = 0; r < sc.lidar.rings(); ++r) {
      const double az = sc.lidar.azimuth(c), el = sc.lidar.elevations[r];
      const Vec3 d(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
      const auto hit = sc.world.raycast(T.translation(), T.linear() * d, sc.lidar.max_range);
      if (hit) info += hit->normal * hit->normal.transpose();
    }
  const Eigen::SelfAdjointEigenSolver<Mat3> eig(info);
  return {eig.eigenvalues(), eig.eigenvectors().col(0)};
}

TEST(Degeneracy, CorridorIsDegenerateAlongItsAxisOnly) {
  ScenarioOptions o;
  o.name = "corridor";
  const Scenario sc = makeScenario(o);
  // Halfway through the 150 m corridor (it starts 40 m along the path, at 1.5 m/s).
  const double t = sc.start_time + 2.5 + (40.0 + 75.0) / 1.5;
  const Vec3 p = sc.trajectory.position(t);
  ASSERT_GT(p.x(), 90.0);
  ASSERT_LT(p.x(), 150.0);
  const auto [values, weakest] = translationInformation(sc, t);
  EXPECT_LT(values(0) / values(2), 1e-3);
  EXPECT_GT(std::abs(weakest.x()), 0.99);  // the corridor runs along world x
  EXPECT_GT(values(1) / values(2), 0.05);
}

TEST(Degeneracy, OpenScenariosConstrainEveryDirection) {
  for (const char* name : {"walking", "campus", "drive", "park"}) {
    ScenarioOptions o;
    o.name = name;
    o.duration = 30.0;
    const Scenario sc = makeScenario(o);
    const auto [values, weakest] = translationInformation(sc, sc.start_time + 20.0);
    (void)weakest;
    EXPECT_GT(values(0) / values(2), 0.005) << name;
  }
}

}  // namespace
}  // namespace liosam::sim
