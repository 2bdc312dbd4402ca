#include "liosam/sim/scenario.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "liosam/sim/scenario_design.hpp"
#include "liosam/sim/world_builder.hpp"

namespace liosam::sim {
namespace {

constexpr double kControlDt = 0.05;  // s between trajectory control points
constexpr double kTwoPi = 6.283185307179586;

struct Sample {
  double v[6];  // x, y, z, yaw, pitch, roll
};

// The platform's design pose at local time t (before the spline smooths it).
Sample designSample(const Design& d, const Terrain& terrain, const TimeLaw& law, double t) {
  Sample s{};
  const Path* path = d.path ? &*d.path : nullptr;
  const double h = 0.05;
  const double arc = path ? law.arcLength(t) : 0.0;
  const PathState st = path ? path->at(arc) : PathState{};
  const double speed = path ? (law.arcLength(t + h) - law.arcLength(t - h)) / (2 * h) : 0.0;
  const double accel =
      path ? (law.arcLength(t + h) - 2 * arc + law.arcLength(t - h)) / (h * h) : 0.0;
  const Vec2 fwd(std::cos(st.heading), std::sin(st.heading)), left(-fwd.y(), fwd.x());
  Vec2 xy = st.xy;
  double z_extra = 0.0, pitch = d.pitch_offset, roll = 0.0;
  if (d.gait) {
    // Steps at ~1.9 Hz: vertical bob, lateral sway at half the rate, rig nodding.
    const double walk = std::min(speed / 1.4, 1.0);
    const double phase = kTwoPi * 1.9 * t;
    z_extra += walk * 0.025 * std::sin(phase);
    xy += walk * 0.02 * std::sin(0.5 * phase) * left;
    pitch += walk * 1.5 * 0.0174533 * std::sin(phase + 0.6);
    roll += walk * 2.0 * 0.0174533 * std::sin(0.5 * phase + 1.1);
  }
  double ground = terrain.smoothHeight(xy.x(), xy.y());
  if (d.platform != Platform::Handheld) {
    // Attitude from the ground under the wheels, plus body roll/pitch of a car.
    const double L = d.platform == Platform::Car ? 1.35 : 0.25;
    const double W = d.platform == Platform::Car ? 0.8 : 0.2;
    const Vec2 f = L * fwd, l = W * left;
    const double hf = terrain.smoothHeight(xy.x() + f.x(), xy.y() + f.y());
    const double hb = terrain.smoothHeight(xy.x() - f.x(), xy.y() - f.y());
    const double hl = terrain.smoothHeight(xy.x() + l.x(), xy.y() + l.y());
    const double hr = terrain.smoothHeight(xy.x() - l.x(), xy.y() - l.y());
    pitch += -std::atan((hf - hb) / (2 * L));
    roll += std::atan((hl - hr) / (2 * W));
    ground = 0.25 * (hf + hb + hl + hr);
    if (d.platform == Platform::Car) {
      roll += 0.008 * speed * speed * st.curvature;  // leans out of the turn
      pitch += -0.006 * accel;                       // dives when braking
    }
  }
  s.v[0] = xy.x();
  s.v[1] = xy.y();
  s.v[2] = ground + d.mount_height + z_extra;
  s.v[3] = st.heading;
  s.v[4] = pitch;
  s.v[5] = roll;
  return s;
}

double fractionToTime(double f, double t0, double t1) { return t0 + f * (t1 - t0); }

}  // namespace

const std::vector<std::string>& scenarioNames() {
  static const std::vector<std::string> names = {"rotation", "walking", "campus",
                                                 "park",     "drive",   "corridor"};
  return names;
}

Scenario makeScenario(const ScenarioOptions& opt) {
  Design d = designScenario(opt.name, opt.scale);
  if (!(opt.duration >= 0.0)) throw std::invalid_argument("scenario: duration must be >= 0");
  if (opt.imu_rate < 50.0 || opt.imu_rate > 2000.0)
    throw std::invalid_argument("scenario: imu_rate must be in [50, 2000] Hz");
  if (!(opt.standstill >= 0.0)) throw std::invalid_argument("scenario: standstill must be >= 0");
  if (opt.standstill > 0.0) d.static_start = opt.standstill;
  if (opt.open_field) d.world = WorldParams{d.world.clearance, d.world.band, 0.0, 0.0, 0.0, 0.0, 0.0, {}};
  Scenario sc;
  sc.options = opt;
  sc.description = d.description;
  sc.lidar = opt.ouster ? ouster(opt.lidar_beams) : velodyne(opt.lidar_beams);

  Terrain terrain(d.terrain, opt.seed);
  if (d.world.corridor) {
    d.world.corridor->floor_z = terrain.smoothHeight(d.world.corridor->start.x(),
                                                     d.world.corridor->start.y());
    terrain.addFlatZone(corridorFloor(*d.world.corridor));
  }
  // Timeline (local time): standstill, motion, standstill.
  const double move_start = d.static_start;
  TimeLaw law;
  double move_end = move_start + d.hold_duration;
  if (d.path) {
    law = TimeLaw(*d.path, move_start, d.speed_accel, d.lateral_accel);
    move_end = law.endTime();
  }
  const double total = move_end + d.static_end;

  // Extra motion only while moving.
  for (auto& channel : d.waves)
    for (Sinusoid& w : channel) {
      w.t_on = std::max(w.t_on, move_start);
      if (w.t_off >= 1e299) w.t_off = move_end;
    }
  const int n = static_cast<int>(std::ceil((total + 1.0) / kControlDt)) + 8;
  std::array<std::vector<double>, 6> control;
  for (auto& c : control) c.resize(n);
  for (int i = 0; i < n; ++i) {
    const double t = (i - 2) * kControlDt;
    const Sample s = designSample(d, terrain, law, std::max(t, 0.0));
    for (int k = 0; k < 6; ++k) control[k][i] = s.v[k];
  }
  std::array<Signal, 6> signals;
  for (int k = 0; k < 6; ++k) {
    signals[k].spline = QuinticBSpline(0.0, kControlDt, std::move(control[k]));
    signals[k].waves = d.waves[k];
  }
  const double epoch = opt.start_stamp;
  sc.trajectory = TrajectoryModel(epoch, epoch, epoch + total, signals, d.R_platform_imu);

  // Recorded span.
  const double rec_start = opt.moving_start ? move_start + 2.0 : 0.0;
  double rec_end = total;
  if (opt.duration > 0.0) rec_end = std::min(total, rec_start + opt.duration);
  if (rec_end - rec_start < 0.2) throw std::invalid_argument("scenario: duration too short");
  sc.start_time = epoch + rec_start;
  sc.end_time = epoch + rec_end;

  // The world around the part of the path that is recorded (plus what the lidar sees ahead).
  std::vector<PathState> samples;
  if (d.path) {
    const double s0 = law.arcLength(rec_start), s1 = law.arcLength(rec_end);
    sc.path_length = s1 - s0;
    const double from = std::max(0.0, s0 - 60.0), to = std::min(d.path->length(), s1 + 60.0);
    for (double s = from; s <= to; s += 1.0) samples.push_back(d.path->at(s));
  } else {
    for (int i = 0; i < 16; ++i) {  // a small circle: keeps objects off the standing spot
      PathState st;
      st.xy = 1.0 * Vec2(std::cos(kTwoPi * i / 16), std::sin(kTwoPi * i / 16));
      st.heading = kTwoPi * i / 16 + 0.5 * kTwoPi / 2;
      samples.push_back(st);
    }
  }
  sc.world = buildWorld(d.world, std::move(terrain), samples, opt.seed);

  // Sensors.
  const Pose T_platform_imu = [&] {
    Pose T = Pose::Identity();
    T.linear() = d.R_platform_imu;
    return T;
  }();
  sc.T_imu_lidar = T_platform_imu.inverse() * d.T_platform_lidar;
  sc.imu.rate = opt.imu_rate;
  sc.imu.orientation = !opt.six_axis;
  sc.imu.noisy = !opt.noise_free;
  sc.gps.sigma_horizontal = d.gps_sigma;
  sc.gps.sigma_vertical = 3.0 * d.gps_sigma;
  const double m0 = epoch + move_start, m1 = epoch + move_end;
  for (const auto& [a, b] : d.gps_outages)
    sc.gps.outages.emplace_back(fractionToTime(a, m0, m1), fractionToTime(b, m0, m1));
  if (!d.gps_available.empty()) {
    // Outages are the gaps between the available windows (before the first one too).
    double from = sc.start_time - 1.0;
    for (const auto& [a, b] : d.gps_available) {
      const double ta = a <= 0.0 ? epoch : fractionToTime(a, m0, m1);
      if (ta > from) sc.gps.outages.emplace_back(from, ta);
      from = b >= 1.0 ? epoch + total + 1.0 : fractionToTime(b, m0, m1);
    }
    if (from < sc.end_time + 1.0) sc.gps.outages.emplace_back(from, sc.end_time + 1.0);
  }
  return sc;
}

}  // namespace liosam::sim
