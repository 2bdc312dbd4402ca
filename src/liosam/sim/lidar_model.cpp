#include "liosam/sim/lidar_model.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace liosam::sim {
namespace {
constexpr double kPi = 3.141592653589793;
constexpr double kDeg = kPi / 180.0;

std::vector<double> uniformElevations(int beams, double lo_deg, double hi_deg) {
  std::vector<double> e(beams);
  for (int i = 0; i < beams; ++i) e[i] = (lo_deg + (hi_deg - lo_deg) * i / (beams - 1)) * kDeg;
  return e;
}
}  // namespace

double LidarModel::azimuth(int column) const {
  return kPi - 2.0 * kPi * static_cast<double>(column) / columns;
}

double LidarModel::firingTime(int ring, int column) const {
  return period() * static_cast<double>(column) / columns + ring_time_offsets[ring];
}

LidarModel vlp16() {
  LidarModel m;
  m.name = "VLP-16";
  m.elevations = uniformElevations(16, -15.0, 15.0);
  // Lasers fire every 2.304 us in id order; id 2k has elevation -15 + 2k deg (ring k) and
  // id 2k + 1 has elevation 1 + 2k deg (ring 8 + k).
  m.ring_time_offsets.resize(16);
  for (int r = 0; r < 16; ++r) {
    const int laser_id = r < 8 ? 2 * r : 2 * (r - 8) + 1;
    m.ring_time_offsets[r] = laser_id * 2.304e-6;
  }
  return m;
}

LidarModel velodyne(int beams) {
  if (beams == 16) return vlp16();
  LidarModel m;
  m.columns = 1800;
  switch (beams) {
    case 32: m.name = "HDL-32E"; m.elevations = uniformElevations(32, -30.67, 10.67); break;
    case 64: m.name = "HDL-64E"; m.elevations = uniformElevations(64, -24.9, 2.0); break;
    case 128: m.name = "VLS-128"; m.elevations = uniformElevations(128, -25.0, 15.0); break;
    default: throw std::invalid_argument("velodyne: unsupported beam count " + std::to_string(beams));
  }
  m.max_range = 120.0;
  // Beams fire in groups of 16 spread over the column's 55 us firing cycle.
  m.ring_time_offsets.resize(beams);
  for (int r = 0; r < beams; ++r) m.ring_time_offsets[r] = (r % 16) * 2.304e-6 + (r / 16) * 0.4e-6;
  return m;
}

LidarModel ouster(int beams) {
  if (beams != 32 && beams != 64 && beams != 128)
    throw std::invalid_argument("ouster: unsupported beam count " + std::to_string(beams));
  LidarModel m;
  m.name = "OS1-" + std::to_string(beams);
  m.elevations = uniformElevations(beams, -22.5, 22.5);
  m.ring_time_offsets.assign(beams, 0.0);
  m.columns = 1024;
  m.min_range = 0.3;
  m.max_range = 120.0;
  m.range_noise = 0.03;
  m.ouster_style = true;
  m.frame_id = "os_sensor";
  return m;
}

}  // namespace liosam::sim
