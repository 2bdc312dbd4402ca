#pragma once
// Spinning lidar models: beam elevations, firing times within a column, columns per turn,
// range limits and noise. VLP-16 is the default; 32/64/128-beam and Ouster-style (all beams
// of a column fire together, points stored ring by ring, time in ns) variants are provided.
#include <string>
#include <vector>

namespace liosam::sim {

struct LidarModel {
  std::string name = "VLP-16";
  std::vector<double> elevations;        // rad, index = ring (0 = lowest beam)
  std::vector<double> ring_time_offsets; // s after the column's firing start, per ring
  int columns = 1800;                    // firings per revolution
  double rate = 10.0;                    // revolutions per second
  double min_range = 0.4;                // m; closer returns are not reported
  double max_range = 100.0;              // m
  double range_noise = 0.02;             // m, standard deviation
  double spurious_rate = 5e-4;           // fraction of rays returning a random short range
  bool ouster_style = false;             // points stored ring-major, column-synchronous
  std::string frame_id = "velodyne";

  int rings() const { return static_cast<int>(elevations.size()); }
  double period() const { return 1.0 / rate; }
  /// Azimuth of a column, rad, in the lidar frame (x forward, y left, z up). The head spins
  /// clockwise seen from above and starts behind the sensor (azimuth pi).
  double azimuth(int column) const;
  /// Firing time of a ray after the scan start, s.
  double firingTime(int ring, int column) const;
};

/// Velodyne VLP-16: 16 beams at -15..+15 deg, 1800 columns at 10 Hz, interleaved firing order.
LidarModel vlp16();
/// Velodyne-style spinning lidar with `beams` in {16, 32, 64, 128} (HDL-32E, HDL-64E, VLS-128
/// elevation spans); 16 gives vlp16().
LidarModel velodyne(int beams);
/// Ouster OS1-style: `beams` in {32, 64, 128}, +-22.5 deg, 1024 columns at 10 Hz.
LidarModel ouster(int beams);

}  // namespace liosam::sim
