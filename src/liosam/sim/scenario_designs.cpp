#include <cmath>
#include <stdexcept>

#include "liosam/sim/random.hpp"
#include "liosam/sim/scenario_design.hpp"

namespace liosam::sim {
namespace {

constexpr double kPi = 3.141592653589793;
constexpr double kDeg = kPi / 180.0;

Mat3 rotZ(double a) { return Eigen::AngleAxisd(a, Vec3::UnitZ()).toRotationMatrix(); }
Mat3 rotY(double a) { return Eigen::AngleAxisd(a, Vec3::UnitY()).toRotationMatrix(); }
Mat3 rotX(double a) { return Eigen::AngleAxisd(a, Vec3::UnitX()).toRotationMatrix(); }

// Waypoints scaled about the origin (short versions of a scenario keep its shape).
std::vector<Vec2> scaled(std::vector<Vec2> v, double k) {
  for (Vec2& p : v) p *= k;
  return v;
}

Pose makePose(const Mat3& R, const Vec3& t) {
  Pose T = Pose::Identity();
  T.linear() = R;
  T.translation() = t;
  return T;
}

// Handheld rig: IMU upside down and turned 35 deg under the lidar, lidar tilted 6 deg down,
// 0.21 m lever arm.
void handheldRig(Design& d) {
  d.platform = Platform::Handheld;
  d.R_platform_imu = rotZ(35 * kDeg) * rotX(kPi);
  d.T_platform_lidar = makePose(rotY(6 * kDeg), Vec3(0.08, -0.05, 0.19));
  d.mount_height = 1.3;
  d.pitch_offset = 4 * kDeg;
  d.gait = true;
}

void ugvRig(Design& d) {
  d.platform = Platform::Ugv;
  d.R_platform_imu = rotZ(-90 * kDeg) * rotY(20 * kDeg);
  d.T_platform_lidar = makePose(rotZ(3 * kDeg), Vec3(-0.12, 0.03, 0.22));
  d.mount_height = 0.35;
  // 10-30 Hz vibration of a vehicle without suspension.
  const double f[4] = {11.3, 16.7, 23.1, 28.9};
  for (int i = 0; i < 4; ++i) {
    d.waves[0].push_back({0.00015, f[i], 0.7 * i, 0, 1e300, 1.0});
    d.waves[1].push_back({0.00015, f[i] * 1.07, 1.3 * i, 0, 1e300, 1.0});
    d.waves[2].push_back({0.00025, f[i] * 0.93, 2.1 * i, 0, 1e300, 1.0});
    d.waves[4].push_back({0.0012, f[i] * 1.11, 0.4 * i, 0, 1e300, 1.0});
    d.waves[5].push_back({0.0015, f[i] * 0.97, 2.9 * i, 0, 1e300, 1.0});
  }
}

void carRig(Design& d) {
  d.platform = Platform::Car;
  d.R_platform_imu = rotZ(180 * kDeg) * rotX(-15 * kDeg);
  d.T_platform_lidar = makePose(rotZ(-2 * kDeg) * rotY(1.5 * kDeg), Vec3(0.2, 0.0, 0.22));
  d.mount_height = 1.55;
  const double f[3] = {9.7, 14.2, 21.5};  // engine and road
  for (int i = 0; i < 3; ++i) {
    d.waves[2].push_back({0.0003, f[i], 1.1 * i, 0, 1e300, 1.0});
    d.waves[4].push_back({0.0004, f[i] * 1.05, 0.5 * i, 0, 1e300, 1.0});
    d.waves[5].push_back({0.0004, f[i] * 0.95, 1.7 * i, 0, 1e300, 1.0});
  }
}

Design rotation(double k) {
  Design d;
  d.description = "handheld, standing, aggressive rotations";
  handheldRig(d);
  d.gait = false;
  d.hold_duration = 55.0 * k;
  d.terrain.hill_amplitude = 0.3;
  d.world = WorldParams{};
  d.world.clearance = 4.0;
  d.world.band = 30.0;
  d.world.buildings = 200;
  d.world.walls = 120;
  d.world.poles = 150;
  d.world.trees = 200;
  d.world.cars = 80;
  d.waves[3] = {{72 * kDeg, 0.3, 0.0, 0, 1e300, 2.0}, {8 * kDeg, 0.83, 1.0, 0, 1e300, 2.0}};
  d.waves[4] = {{26 * kDeg, 0.45, 0.5, 0, 1e300, 2.0}, {4 * kDeg, 1.1, 2.0, 0, 1e300, 2.0}};
  d.waves[5] = {{24 * kDeg, 0.55, 2.0, 0, 1e300, 2.0}, {3 * kDeg, 1.3, 0.3, 0, 1e300, 2.0}};
  d.waves[0] = {{0.06, 0.4, 0.0, 0, 1e300, 2.0}};
  d.waves[1] = {{0.05, 0.33, 1.0, 0, 1e300, 2.0}};
  d.waves[2] = {{0.04, 0.5, 2.0, 0, 1e300, 2.0}};
  return d;
}

Design walking(double k) {
  Design d;
  d.description = "handheld fast walk with sharp turns";
  handheldRig(d);
  d.terrain.hill_amplitude = 0.4;
  d.world.clearance = 2.5;
  d.world.buildings = 45;
  d.world.walls = 25;
  d.world.poles = 40;
  d.world.trees = 60;
  d.world.cars = 10;
  d.path = Path::polyline(scaled({{0, 0}, {80, 0}, {80, 60}, {20, 60}, {20, 110}, {130, 110},
                                  {130, 30}, {200, 30}, {200, 140}, {90, 140}, {90, 180}, {150, 180}},
                                 k),
                          1.5, {1.5}, false);
  d.speed_accel = 0.8;
  d.lateral_accel = 1.5;
  // Looking around while walking.
  d.waves[3] = {{25 * kDeg, 0.15, 0.0, 0, 1e300, 2.0}, {10 * kDeg, 0.4, 1.0, 0, 1e300, 2.0},
                {6 * kDeg, 0.9, 2.0, 0, 1e300, 2.0}};
  d.waves[4] = {{5 * kDeg, 0.23, 0.3, 0, 1e300, 2.0}};
  d.gps_sigma = 1.5;
  return d;
}

Design campus(double k) {
  Design d;
  d.description = "handheld walk among buildings, back to the start";
  handheldRig(d);
  d.terrain.hill_amplitude = 1.0;
  d.terrain.hill_wavelength = 150.0;
  d.world.clearance = 3.0;
  d.world.buildings = 50;
  d.world.walls = 20;
  d.world.poles = 35;
  d.world.trees = 70;
  d.world.cars = 15;
  d.path = Path::polyline(scaled({{0, 0}, {220, 0}, {220, -130}, {350, -130}, {350, -330},
                                  {130, -330}, {130, -210}, {0, -210}},
                                 k),
                          2.0, {1.45}, true);
  d.speed_accel = 0.8;
  d.waves[3] = {{15 * kDeg, 0.12, 0.0, 0, 1e300, 2.0}, {8 * kDeg, 0.5, 1.0, 0, 1e300, 2.0}};
  d.gps_available = {{0.0, 0.05}, {0.30, 0.36}, {0.62, 0.66}, {0.97, 1.0}};
  d.gps_sigma = 1.2;
  return d;
}

Design park(double k) {
  Design d;
  d.description = "UGV on a trail through dense trees, vibration, hills, loop";
  ugvRig(d);
  d.terrain.hill_amplitude = 10.0;
  d.terrain.hill_wavelength = 450.0;
  d.terrain.bump_amplitude = 0.05;
  d.world.clearance = 1.8;
  d.world.band = 25.0;
  d.world.buildings = 2;
  d.world.walls = 3;
  d.world.poles = 4;
  d.world.trees = 450;
  d.world.cars = 1;
  // A winding loop (fixed shape, independent of the world seed) scaled to 2.9 km.
  CounterRng rng(0x9a7c);
  std::vector<Vec2> v;
  const int n = 30;
  for (int i = 0; i < n; ++i) {
    const double a = -2.0 * kPi * i / n;  // clockwise
    const double r = rng.uniform(0.72, 1.0);
    v.emplace_back(r * std::cos(a), r * std::sin(a));
  }
  double perimeter = 0.0;
  for (int i = 0; i < n; ++i) perimeter += (v[(i + 1) % n] - v[i]).norm();
  const double f = 2900.0 * k / perimeter;
  const Vec2 first = v[0];
  for (Vec2& p : v) p = f * (p - first);  // first vertex at the origin
  d.path = Path::polyline(v, 4.0, {1.2}, true);
  d.speed_accel = 0.5;
  d.lateral_accel = 0.8;
  d.gps_available = {{0.0, 0.06}, {0.22, 0.27}, {0.48, 0.52}, {0.75, 0.8}, {0.96, 1.0}};
  d.gps_sigma = 0.8;
  return d;
}

Design drive(double k) {
  Design d;
  d.description = "car over hills, figure-eight and loop";
  carRig(d);
  d.terrain.hill_amplitude = 8.0;
  d.terrain.hill_wavelength = 300.0;
  d.world.clearance = 5.0;
  d.world.band = 50.0;
  d.world.buildings = 25;
  d.world.walls = 10;
  d.world.poles = 40;
  d.world.trees = 30;
  d.world.cars = 30;
  d.path = Path::polyline(scaled({{0, 0}, {300, 200}, {300, 0}, {0, 200}, {0, 0}, {-250, 0},
                                  {-250, -180}, {0, -180}},
                                 k),
                          20.0, {15.0, 11.0, 15.0, 11.0, 12.0, 11.0, 12.0, 11.0}, true);
  d.speed_accel = 2.0;
  d.lateral_accel = 3.0;
  d.gps_outages = {{0.25, 0.40}, {0.70, 0.78}};
  d.gps_sigma = 1.0;
  return d;
}

Design corridor(double k) {
  Design d;
  d.description = "UGV through a 150 m featureless corridor";
  ugvRig(d);
  d.terrain.hill_amplitude = 0.6;
  d.world.clearance = 3.0;
  d.world.buildings = 40;
  d.world.walls = 10;
  d.world.poles = 20;
  d.world.trees = 40;
  d.world.cars = 5;
  CorridorSpec c;
  c.start = Vec2(40.0 * k, 0.0);
  c.heading = 0.0;
  c.length = 150.0 * k;
  d.world.corridor = c;
  d.path = Path::polyline(scaled({{0, 0}, {230, 0}, {245, 12}}, k), 5.0, {1.5}, false);
  d.speed_accel = 0.5;
  return d;
}

}  // namespace

Design designScenario(const std::string& name, double scale) {
  if (!(scale > 0.0 && scale <= 1.0))
    throw std::invalid_argument("scenario: scale must be in (0, 1]");
  if (name == "rotation") return rotation(scale);
  if (name == "walking") return walking(scale);
  if (name == "campus") return campus(scale);
  if (name == "park") return park(scale);
  if (name == "drive") return drive(scale);
  if (name == "corridor") return corridor(scale);
  throw std::invalid_argument("unknown scenario '" + name +
                              "' (rotation, walking, campus, park, drive, corridor)");
}

}  // namespace liosam::sim
