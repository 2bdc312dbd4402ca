#pragma once
// Named simulation scenarios modelled on the LIO-SAM paper's datasets. A Scenario bundles
// everything needed to generate a recording: the world, the true IMU trajectory, the lidar
// model, the IMU-lidar extrinsic, IMU and GPS error models, and the recorded time span.
//
//   rotation  handheld, standing, aggressive rotations up to ~200 deg/s, ~60 s
//   walking   handheld fast walk with sharp turns, ~0.8 km, open path
//   campus    handheld walk among buildings returning to the start, ~1.4 km, GPS only in a
//             few open stretches
//   park      UGV on a trail through dense trees, 10-30 Hz vibration, ~19 m elevation
//             change, ~2.9 km loop back to the start
//   drive     car at 5-15 m/s over hills, figure-eight plus a loop, ~2 km, GPS outages
//   corridor  UGV through a 150 m featureless corridor (degenerate geometry)
//
// Each recording starts with ~2.5 s standing still (IMU initialisation; `standstill` sets
// another length) unless moving_start.
#include <cstdint>
#include <string>
#include <vector>

#include "liosam/core/types.hpp"
#include "liosam/sim/gps_simulator.hpp"
#include "liosam/sim/imu_simulator.hpp"
#include "liosam/sim/lidar_model.hpp"
#include "liosam/sim/trajectory_model.hpp"
#include "liosam/sim/world.hpp"

namespace liosam::sim {

struct ScenarioOptions {
  std::string name = "walking";
  double duration = 0.0;      // s of recording; 0 = the scenario's full length
  double scale = 1.0;         // (0, 1]: shrinks the path keeping its shape (a short loop
                              // still returns to its start), unlike duration, which cuts it
  std::uint64_t seed = 1;     // world layout and all sensor noise
  int lidar_beams = 16;       // 16, 32, 64 or 128
  bool ouster = false;        // Ouster-style lidar (t in ns, ring-major points)
  double imu_rate = 200.0;    // Hz (200 or 500)
  bool six_axis = false;      // IMU without orientation output
  bool omit_ring_time = false;  // clouds without ring/time fields (XYZI)
  bool moving_start = false;  // skip the initial standstill
  double standstill = 0.0;    // s standing still before the motion; 0 = the scenario's own
  bool open_field = false;    // the terrain alone: no buildings, walls, poles, trees or cars
  bool noise_free = false;    // exact IMU and lidar (for tests)
  double start_stamp = 1.7e9; // absolute time of the trajectory's local time 0
};

struct Scenario {
  ScenarioOptions options;
  std::string description;
  World world;
  TrajectoryModel trajectory;  // T_world_imu; world = ENU at gps.origin_lla
  LidarModel lidar;
  Pose T_imu_lidar = Pose::Identity();  // p_imu = T_imu_lidar * p_lidar
  ImuParams imu;
  GpsParams gps;
  bool gps_enabled = true;
  double start_time = 0.0;  // recorded span, absolute seconds
  double end_time = 0.0;
  double path_length = 0.0;  // m, of the recorded span (approximate)
};

/// The scenario names makeScenario accepts.
const std::vector<std::string>& scenarioNames();

/// Builds a scenario; throws std::invalid_argument naming an unknown scenario or option.
Scenario makeScenario(const ScenarioOptions& options);

}  // namespace liosam::sim
