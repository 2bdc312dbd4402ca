#pragma once
// The recipe of a named scenario, before it is turned into signals and a world (internal to
// the simulator; scenario.cpp assembles it).
#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "liosam/sim/path.hpp"
#include "liosam/sim/signal.hpp"
#include "liosam/sim/terrain.hpp"
#include "liosam/sim/world_builder.hpp"

namespace liosam::sim {

enum class Platform { Handheld, Ugv, Car };

struct Design {
  std::string description;
  Platform platform = Platform::Handheld;
  TerrainParams terrain;
  WorldParams world;
  std::optional<Path> path;   // none: the platform stays at the origin
  double hold_duration = 0.0; // s of motion without a path (rotation scenario)
  double speed_accel = 1.0;   // m/s^2 along the path
  double lateral_accel = 1.5; // m/s^2 in turns
  double static_start = 2.5;  // s standing still at the start
  double static_end = 2.0;    // s standing still at the end
  double mount_height = 1.3;  // m, IMU above the ground
  double pitch_offset = 0.0;  // rad, constant platform pitch (a handheld tilted down)
  /// Extra motion in local time on x, y, z, yaw, pitch, roll; their windows are set by the
  /// assembler to the moving part of the recording when t_off is left at its default.
  std::array<std::vector<Sinusoid>, 6> waves;
  bool gait = false;          // walker's bob and sway
  /// Fractions of the motion time [from, to) during which GPS is available (empty: always),
  /// or in which it is out.
  std::vector<std::pair<double, double>> gps_available;
  std::vector<std::pair<double, double>> gps_outages;
  double gps_sigma = 1.0;
  Mat3 R_platform_imu = Mat3::Identity();
  Pose T_platform_lidar = Pose::Identity();
};

/// `scale` in (0, 1] shrinks the path (and the rotation scenario's length) keeping its shape.
/// Throws std::invalid_argument for an unknown name or a bad scale.
Design designScenario(const std::string& name, double scale = 1.0);

}  // namespace liosam::sim
