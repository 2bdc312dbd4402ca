#include "liosam/odometry/sim_run.hpp"

#include <algorithm>
#include <cmath>

#include "liosam/sim/imu_simulator.hpp"
#include "liosam/sim/lidar_simulator.hpp"
#include "liosam/sim/recording.hpp"

namespace liosam::odometry::test {

double SimRun::maxPositionError() const {
  if (scans.empty()) return 0.0;
  const Pose align = scans.front().truth * scans.front().result.state.pose().inverse();
  double worst = 0.0;
  for (const SimRunScan& s : scans)
    worst = std::max(worst, ((align * s.result.state.pose()).translation() - s.truth.translation()).norm());
  return worst;
}

SimRun runScenario(const sim::ScenarioOptions& options, const std::function<bool(double)>& drop_scan,
                   const std::function<void(Config&)>& configure) {
  SimRun run;
  run.scenario = sim::makeScenario(options);
  const sim::Scenario& sc = run.scenario;
  run.config = parseConfig(sim::paramsYaml(sc), "simulated " + options.name);
  if (configure) configure(run.config);
  LidarInertialOdometry lio(run.config);
  sim::ImuSimulator imu(sc.trajectory, sc.imu, sc.start_time, options.seed);
  // The bias the simulator used for the sample at each IMU time (for the truth at a scan).
  std::vector<std::pair<double, imu::ImuBias>> biases;
  sim::ScanOptions scan_options;
  scan_options.seed = options.seed;
  scan_options.noise = !options.noise_free;
  auto collect = [&](const std::vector<ScanResult>& results) {
    for (const ScanResult& r : results) {
      SimRunScan s;
      s.result = r;
      s.truth = sc.trajectory.pose(r.state.t);
      s.true_velocity = sc.trajectory.velocity(r.state.t);
      const auto at = std::lower_bound(biases.begin(), biases.end(), r.state.t,
                                       [](const auto& b, double t) { return b.first < t; });
      if (at != biases.end()) s.true_bias = at->second;
      run.scans.push_back(s);
    }
  };
  const double period = sc.lidar.period();
  const auto n_scans = static_cast<std::uint64_t>(std::floor((sc.end_time - sc.start_time) / period + 1e-9));
  auto imuUntil = [&](double t) {
    while (imu.nextTime() <= t) {
      imu::ImuBias b;
      b.acc = imu.accBias();
      b.gyr = imu.gyroBias();
      biases.emplace_back(imu.nextTime(), b);
      lio.addImu(imu.next());
    }
  };
  for (std::uint64_t k = 0; k < n_scans; ++k) {
    const double t = sc.start_time + static_cast<double>(k) * period;
    imuUntil(t);
    if (drop_scan && drop_scan(t - sc.start_time)) continue;
    lio.addScan(sim::simulateScan(sc.world, sc.trajectory, sc.T_imu_lidar, sc.lidar, t, k, scan_options));
    collect(lio.process());
  }
  imuUntil(sc.end_time);
  collect(lio.process(true));
  run.counters = lio.counters();
  return run;
}

}  // namespace liosam::odometry::test
