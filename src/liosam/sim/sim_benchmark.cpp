// ms per simulated lidar sweep, on one core (TBB off) and with TBB over columns.
#include <benchmark/benchmark.h>

#include "liosam/sim/lidar_simulator.hpp"
#include "liosam/sim/scenario.hpp"

namespace liosam::sim {
namespace {

void scanBenchmark(benchmark::State& state, const char* name, bool parallel) {
  ScenarioOptions o;
  o.name = name;
  o.duration = 20.0;
  const Scenario sc = makeScenario(o);
  ScanOptions so;
  so.parallel = parallel;
  std::uint64_t k = 0;
  std::size_t points = 0;
  for (auto _ : state) {
    const double t = sc.start_time + 3.0 + 0.1 * static_cast<double>(k % 150);
    const LidarScan scan = simulateScan(sc.world, sc.trajectory, sc.T_imu_lidar, sc.lidar, t, k++, so);
    points += scan.points.size();
    benchmark::DoNotOptimize(scan.points.data());
  }
  state.counters["points"] = static_cast<double>(points) / static_cast<double>(state.iterations());
}

BENCHMARK_CAPTURE(scanBenchmark, walking_1core, "walking", false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(scanBenchmark, park_1core, "park", false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(scanBenchmark, drive_1core, "drive", false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(scanBenchmark, campus_tbb, "campus", true)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace liosam::sim

BENCHMARK_MAIN();
