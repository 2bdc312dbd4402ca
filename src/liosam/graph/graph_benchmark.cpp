// Cost of a full re-solve of the keyframe graph: a drifting chain of N keyframes (a square
// spiral: 100 m squares stacked, so old places are revisited) with a loop factor every 100
// keyframes back to the previous lap, solved once from the odometry initialization (what the
// first loop closure costs) and re-solved from the solution after one more loop factor
// (what each later loop or GPS factor costs). Also: one loop verification (map of the
// match's +-12 neighbours, two two-stage registrations) and one Scan Context query, on the
// simulated campus keyframes of the tests.
#include <benchmark/benchmark.h>

#include "liosam/graph/loop_closure.hpp"
#include "liosam/graph/pose_graph.hpp"
#include "liosam/graph/sim_keyframes.hpp"
#include "liosam/graph/test_paths.hpp"

namespace liosam::graph {
namespace {

Matrix6d information() {
  Matrix6d info = Matrix6d::Zero();
  info.diagonal() << Vec3::Constant(1e4), Vec3::Constant(1e6);
  return info;
}

std::unique_ptr<PoseGraph> buildGraph(int n, bool with_loops) {
  std::vector<Pose> truth;
  const std::vector<Pose> lap = test_paths::square(25.0, 1.0);  // 101 poses, 100 m
  while (static_cast<int>(truth.size()) < n)
    for (std::size_t i = 0; i + 1 < lap.size() && static_cast<int>(truth.size()) < n; ++i) {
      Pose T = lap[i];
      T.translation().z() += 0.01 * truth.size();  // a slow climb: laps do not coincide
      truth.push_back(T);
    }
  const auto rel = test_paths::driftingOdometry(truth, 0.0005, 0.005, 0.01, 0.001, 5);
  const auto odom = test_paths::integrate(truth.front(), rel);
  auto graph = std::make_unique<PoseGraph>();
  graph->addNode(odom.front());
  for (std::size_t i = 0; i < rel.size(); ++i) {
    graph->addNode(odom[i + 1]);
    graph->addOdometry(static_cast<int>(i), static_cast<int>(i + 1), rel[i], information());
  }
  if (with_loops)
    for (int j = 100; j < n; j += 100) {
      graph->addLoop(j - 100, j, truth[j - 100].inverse() * truth[j], information());
    }
  return graph;
}

void BM_FullSolveFromOdometry(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  for (auto _ : state) {
    state.PauseTiming();
    auto graph = buildGraph(n, true);
    state.ResumeTiming();
    const SolveReport r = graph->optimize();
    benchmark::DoNotOptimize(r);
    state.counters["iterations"] = r.iterations;
  }
}
BENCHMARK(BM_FullSolveFromOdometry)->Arg(1000)->Arg(5000)->Iterations(3)->Unit(benchmark::kMillisecond);

void BM_ResolveAfterOneMoreLoop(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  int iterations = 0;
  for (auto _ : state) {
    state.PauseTiming();
    auto graph = buildGraph(n, true);
    graph->optimize();
    // A new loop that disagrees with the solution by 20 cm.
    Pose meas = graph->pose(n - 50).inverse() * graph->pose(n - 1);
    meas.translation() += Vec3(0.2, 0.0, 0.0);
    graph->addLoop(n - 50, n - 1, meas, information());
    state.ResumeTiming();
    const SolveReport r = graph->optimize();
    iterations = r.iterations;
    benchmark::DoNotOptimize(r);
  }
  state.counters["iterations"] = iterations;
}
BENCHMARK(BM_ResolveAfterOneMoreLoop)->Arg(1000)->Arg(5000)->Iterations(3)->Unit(benchmark::kMillisecond);

std::vector<Pose> posesOf(const std::vector<odometry::Keyframe>& kfs) {
  std::vector<Pose> poses;
  for (const auto& kf : kfs) poses.push_back(kf.T_world_imu);
  return poses;
}

void BM_LoopVerification(benchmark::State& state) {
  const auto& kfs = test_sim::campusLoop().keyframes;
  const std::vector<Pose> poses = posesOf(kfs);
  std::vector<double> path{0.0};
  for (std::size_t i = 1; i < poses.size(); ++i)
    path.push_back(path.back() + (poses[i].translation() - poses[i - 1].translation()).norm());
  LoopDetector detector;
  for (const auto& kf : kfs) detector.addKeyframe(kf);
  const int query = static_cast<int>(kfs.size()) - 1;
  const std::vector<LoopCandidate> candidates = detector.findCandidates(query, kfs, poses);
  if (candidates.empty()) {
    state.SkipWithError("no candidate");
    return;
  }
  LoopCandidate c = candidates.front();
  c.T_world_lidar_guess.translation() += Vec3(1.0, -0.5, 0.0);  // a drifted guess
  for (auto _ : state) {
    LoopRejection why{};
    benchmark::DoNotOptimize(detector.verify(c, kfs, poses, path, &why));
  }
}
BENCHMARK(BM_LoopVerification)->Unit(benchmark::kMillisecond);

void BM_ScanContextQuery(benchmark::State& state) {
  // A database of n descriptors (the campus keyframes repeated), one query.
  const auto& kfs = test_sim::campusLoop().keyframes;
  ScanContextDatabase db;
  std::vector<ScanContext> descriptors;
  for (const auto& kf : kfs) descriptors.push_back(makeScanContext(kf.cloud, kf.T_world_lidar.linear()));
  const int n = static_cast<int>(state.range(0));
  for (int i = 0; i < n; ++i) db.add(descriptors[static_cast<std::size_t>(i) % descriptors.size()], i);
  for (auto _ : state) benchmark::DoNotOptimize(db.query(descriptors.back(), n + 100.0));
}
BENCHMARK(BM_ScanContextQuery)->Arg(5000)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace liosam::graph

BENCHMARK_MAIN();
