// Speed of the IMU layer: preintegrating 1 s of 200 Hz samples, and one IMU factor
// evaluation with all Jacobians.
#include <memory>

#include <benchmark/benchmark.h>

#include "liosam/imu/imu_factor.hpp"
#include "liosam/imu/test_motion.hpp"

namespace liosam::imu {
namespace {

void BM_Preintegrate1s200Hz(benchmark::State& state) {
  const test::AnalyticMotion m;
  const std::vector<ImuSample> samples = m.samples(-0.02, 1.02, 200.0);
  for (auto _ : state) {
    Preintegration pre(samples, 0.0, 1.0, ImuBias{}, ImuNoise{});
    benchmark::DoNotOptimize(pre.covariance().data());
  }
  state.SetLabel("200 samples");
}
BENCHMARK(BM_Preintegrate1s200Hz)->Unit(benchmark::kMicrosecond);

void BM_ImuFactorEvaluateWithJacobians(benchmark::State& state) {
  const test::AnalyticMotion m;
  auto pre = std::make_shared<Preintegration>(m.samples(-0.02, 0.12, 200.0), 0.0, 0.1,
                                              ImuBias{}, ImuNoise{});
  const ImuFactor factor(pre, gravityVector(m.gravity));
  double pi[7], sbi[9], pj[7], sbj[9];
  toArrays(m.state(0.0), pi, sbi);
  toArrays(m.state(0.1), pj, sbj);
  sbi[6] = 0.01;
  const double* params[] = {pi, sbi, pj, sbj};
  double r[15], J0[15 * 7], J1[15 * 9], J2[15 * 7], J3[15 * 9];
  double* jac[] = {J0, J1, J2, J3};
  for (auto _ : state) {
    factor.Evaluate(params, r, jac);
    benchmark::DoNotOptimize(r);
    benchmark::DoNotOptimize(J3);
  }
}
BENCHMARK(BM_ImuFactorEvaluateWithJacobians)->Unit(benchmark::kNanosecond);

}  // namespace
}  // namespace liosam::imu

BENCHMARK_MAIN();
