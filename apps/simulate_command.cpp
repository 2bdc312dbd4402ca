#include <memory>

#include <fmt/format.h>

#include "commands.hpp"
#include "liosam/sim/recording.hpp"
#include "liosam/sim/scenario.hpp"

namespace liosam::apps {

void addSimulateCommand(CLI::App& app) {
  auto options = std::make_shared<sim::ScenarioOptions>();
  auto out = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand(
      "simulate", "Write a simulated ROS1 bag with ground truth, calibration and params.yaml");
  std::string names;
  for (const auto& n : sim::scenarioNames()) names += (names.empty() ? "" : ", ") + n;
  cmd->add_option("--scenario,-s", options->name, "one of: " + names)->required();
  cmd->add_option("--out,-o", *out, "output folder")->required();
  cmd->add_option("--duration,-d", options->duration, "seconds to record (0 = full scenario)");
  cmd->add_option("--scale", options->scale, "(0, 1]: shrink the path keeping its shape (short loops still close)");
  cmd->add_option("--seed", options->seed, "world layout and sensor noise seed");
  cmd->add_option("--beams", options->lidar_beams, "lidar beams: 16, 32, 64 or 128");
  cmd->add_flag("--ouster", options->ouster, "Ouster-style clouds (t in ns, ring uint8)");
  cmd->add_option("--imu-rate", options->imu_rate, "IMU rate, Hz (200 or 500)");
  cmd->add_flag("--six-axis", options->six_axis, "IMU without orientation output");
  cmd->add_flag("--no-ring-time", options->omit_ring_time, "clouds without ring and time fields");
  cmd->add_flag("--moving-start", options->moving_start, "no initial standstill");
  cmd->add_option("--standstill", options->standstill, "seconds standing still before the motion (default: the scenario's ~2.5 s)");
  cmd->add_flag("--noise-free", options->noise_free,
                "exact lidar and IMU: no range noise, IMU noise, biases or stamp jitter (GPS keeps its noise; params.yaml the nominal densities)");
  cmd->add_flag("--open-field", options->open_field, "nothing but the terrain (no buildings, walls, poles, trees, cars)");
  cmd->callback([options, out] {
    guarded([&] {
      const sim::Scenario scenario = sim::makeScenario(*options);
      const sim::RecordingSummary s = sim::simulateToDirectory(scenario, *out);
      fmt::print("{}: {:.0f} s, {} scans, {} IMU samples, {} GPS fixes, {:.1f} MB, {:.1f} s to generate\n",
                 s.bag_path, s.duration, s.scans, s.imu_samples, s.gps_fixes,
                 static_cast<double>(s.bag_bytes) / 1e6, s.wall_seconds);
    });
  });
}

}  // namespace liosam::apps
