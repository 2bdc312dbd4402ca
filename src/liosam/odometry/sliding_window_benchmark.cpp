// Cost of one sliding-window step (add a state, solve, marginalize) at the window size of
// the default config, on the analytic motion of the tests.
#include <benchmark/benchmark.h>

#include "liosam/imu/test_motion.hpp"
#include "liosam/odometry/sliding_window.hpp"

namespace liosam::odometry {
namespace {

void BM_SlidingWindowStep(benchmark::State& state) {
  imu::test::AnalyticMotion motion;
  imu::ImuBias bias;
  bias.acc = Vec3(0.05, -0.04, 0.03);
  bias.gyr = Vec3(0.003, -0.002, 0.004);
  const Vec3 g = imu::gravityVector(motion.gravity);
  WindowParams params;
  params.size = static_cast<int>(state.range(0));
  SlidingWindow window(params, g, Pose::Identity());
  Vector15d sigma = Vector15d::Constant(0.1);
  auto lidarAt = [&](double t) {
    return LidarMeasurement{motion.state(t).pose(), Matrix6d::Identity() * 1e4};
  };
  window.reset(motion.state(0.0), Matrix15d(sigma.cwiseAbs2().asDiagonal()), lidarAt(0.0));
  double t = 0.0;
  double iterations = 0.0;
  for (auto _ : state) {
    const double t1 = t + 0.1;
    const imu::NavState prev = window.newest();
    auto pre = std::make_shared<imu::Preintegration>(motion.samples(t - 0.01, t1 + 0.01, 200.0, bias),
                                                     t, t1, prev.bias, imu::ImuNoise{});
    window.add(pre->predict(prev, g), pre, lidarAt(t1));
    const SolveReport report = window.solve();
    iterations += report.iterations;
    t = t1;
  }
  state.counters["iterations"] = benchmark::Counter(iterations, benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_SlidingWindowStep)->Arg(5)->Arg(10)->Arg(20)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace liosam::odometry

BENCHMARK_MAIN();
