#include "liosam/registration/bias_benchmark_support.hpp"

#include <cmath>

#include "liosam/core/so3.hpp"
#include "liosam/imu/propagation.hpp"

namespace liosam::registration::bench {
namespace {

// White noise at most: the start state carries no bias, so the samples have none.
sim::ImuParams imuParams(const sim::Scenario& sc, bool noisy) {
  sim::ImuParams p = sc.imu;
  p.noisy = noisy;
  p.gyro_bias = p.acc_bias = Vec3::Zero();
  p.noise.gyr_bias_noise = p.noise.acc_bias_noise = 0.0;
  p.stamp_jitter = 0.0;
  return p;
}

}  // namespace

TravelFrame::TravelFrame(const Vec3& velocity)
    : along(velocity.normalized()), across(Vec3::UnitZ().cross(along).normalized()), up(along.cross(across)) {}

DeskewSource::DeskewSource(const sim::Scenario& sc, bool imu, bool noisy, double from, std::uint64_t seed)
    : sc_(sc), imu_(imu), simulator_(sc.trajectory, imuParams(sc, noisy), sc.start_time + from - 1.0, seed) {}

Trajectory DeskewSource::poses(double t0, double t1) {
  Trajectory out;
  if (!imu_) {
    for (double s = t0; s <= t1; s += 0.005) out.push_back({s, sc_.trajectory.pose(s)});
    return out;
  }
  while (simulator_.nextTime() <= t1 + 0.03) buffer_.push(simulator_.next());
  buffer_.pruneBefore(t0 - 0.03);
  const sim::Kinematics k = sc_.trajectory.kinematics(t0);
  imu::NavState x0;
  x0.t = t0;
  x0.q = Quat(k.R_world_imu);
  x0.p = k.position;
  x0.v = k.velocity;
  return imu::posesBetween(x0, buffer_, t0, t1, imu::gravityVector(sc_.imu.noise.gravity));
}

std::optional<frontend::test::Site> siteNamed(const std::string& name) {
  using frontend::test::Site;
  for (Site s : {Site::Ground, Site::Building, Site::Wall, Site::Car, Site::Pole, Site::Trunk, Site::Foliage})
    if (name == frontend::test::toString(s)) return s;
  return std::nullopt;
}

void dropSite(frontend::PointCloud& cloud, frontend::test::Site site, const Pose& T_world_lidar,
              const frontend::test::WorldTruth& truth) {
  frontend::PointCloud kept;
  for (const auto& p : cloud)
    if (truth.at(T_world_lidar * p.cast<double>(), 0.1).site != site) kept.push_back(p);
  cloud.swap(kept);
}

std::optional<CylinderEdgeOffset> cylinderEdgeOffset(const sim::World& world, const Vec3& sensor,
                                                     const Vec3& p_world, const Vec3& from_line) {
  const sim::Cylinder* nearest = nullptr;
  double off_surface = 0.1;
  for (const sim::Cylinder& c : world.cylinders()) {
    const double d = std::abs(std::hypot(p_world.x() - c.cx, p_world.y() - c.cy) - c.radius);
    if (d < off_surface && p_world.z() >= c.z_min && p_world.z() <= c.z_max) {
      off_surface = d;
      nearest = &c;
    }
  }
  if (nearest == nullptr) return std::nullopt;
  const Eigen::Vector2d sight = (p_world - sensor).head<2>().normalized();
  const Eigen::Vector2d across_sight(-sight.y(), sight.x());
  const Eigen::Vector2d to_axis(nearest->cx - p_world.x(), nearest->cy - p_world.y());
  const double outward_sign = across_sight.dot(to_axis) > 0.0 ? -1.0 : 1.0;
  const Vec3 foot = p_world - from_line;
  return CylinderEdgeOffset{outward_sign * from_line.head<2>().dot(across_sight),
                            std::hypot(foot.x() - nearest->cx, foot.y() - nearest->cy) - nearest->radius,
                            outward_sign > 0.0};
}

double headingChange(const Mat3& R_to, const Mat3& R_from) {
  return so3::log(Mat3(R_to * R_from.transpose())).z();
}

}  // namespace liosam::registration::bench
