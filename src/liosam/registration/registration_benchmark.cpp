// Speed of scan-to-map registration on a VLP-16-like feature set (2000 planar + 200 edge
// points) against a 25-keyframe LocalMap of a synthetic street (test_scene.hpp), the cost of
// adding a keyframe, and the local map's knn against nanoflann kd-trees (the original
// rebuilds one over the sub-keyframes for every scan).
#include <memory>

#include <benchmark/benchmark.h>
#include <ceres/manifold.h>
#include <ceres/problem.h>
#include <ceres/solver.h>
#include <nanoflann.hpp>

#include "liosam/core/so3.hpp"
#include "liosam/registration/scan_match_factor.hpp"
#include "liosam/registration/scan_matcher.hpp"
#include "liosam/registration/test_scene.hpp"

namespace liosam::registration {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

/// `target` points of `cloud` at evenly spaced indices.
PointCloud thin(const PointCloud& cloud, std::size_t target) {
  if (cloud.size() <= target) return cloud;
  PointCloud out;
  for (std::size_t j = 0; j < target; ++j) out.push_back(cloud[j * cloud.size() / target]);
  return out;
}

struct Fixture {
  test_scene::Scene scene = test_scene::street();
  LocalMap map = test_scene::mapAlong(scene, 0.0, 25);
  Pose truth = test_scene::poseAlong(25.4);
  test_scene::Features features;
  test_scene::Features next_keyframe;  // lidar frame, at poseAlong(25)
  Fixture() {
    const test_scene::Features full = test_scene::scan(scene, truth, 77);
    features = {thin(full.edges, 200), thin(full.planes, 2000)};
    next_keyframe = test_scene::scan(scene, test_scene::poseAlong(25.0), 1025);
  }
};

const Fixture& fixture() {
  static const Fixture f;
  return f;
}

/// Args: translation error of the guess in mm, rotation error in 0.01 deg, parallel (0/1).
void BM_RegisterScan(benchmark::State& state) {
  const Fixture& f = fixture();
  const Pose guess = test_scene::perturb(f.truth, state.range(0) * 1e-3, state.range(1) * 0.01 * kDeg);
  MatcherParams params;
  params.association.parallel = state.range(2) != 0;
  RegistrationResult r;
  for (auto _ : state) {
    r = registerScan(f.map, f.features.edges, f.features.planes, guess, params);
    benchmark::DoNotOptimize(r);
  }
  state.counters["iterations"] = r.iterations;
  state.counters["error_mm"] = (r.T_world_lidar.translation() - f.truth.translation()).norm() * 1e3;
  state.counters["correspondences"] = r.edge_correspondences + r.plane_correspondences;
  state.counters["searches"] = static_cast<double>(r.map_searches);
}
BENCHMARK(BM_RegisterScan)
    ->ArgNames({"mm", "cdeg", "parallel"})
    ->Args({50, 50, 0})
    ->Args({50, 50, 1})
    ->Args({500, 500, 0})
    ->Args({500, 500, 1})
    ->UseRealTime()  // CPU time would count the calling thread only
    ->Unit(benchmark::kMillisecond);

/// One association pass (knn + line/plane fits for every feature). Arg: parallel (0/1).
void BM_FindCorrespondences(benchmark::State& state) {
  const Fixture& f = fixture();
  AssociationParams params;
  params.parallel = state.range(0) != 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        findCorrespondences(f.map, f.features.edges, f.features.planes, f.truth, params));
  }
}
BENCHMARK(BM_FindCorrespondences)->Arg(0)->Arg(1)->UseRealTime()->Unit(benchmark::kMicrosecond);

/// Adding a keyframe (LIO-SAM-density features) to a full 25-keyframe map, which also drops
/// the oldest one: the per-keyframe cost of the sliding window. Keyframes cycle through 26
/// scans along the street so the map always holds 25 of them.
void BM_AddKeyframe(benchmark::State& state) {
  const Fixture& f = fixture();
  std::vector<KeyframeFeatures> keyframes;
  for (int i = 0; i < 26; ++i) {
    const Pose T = test_scene::poseAlong(i);
    const test_scene::Features features = test_scene::scan(f.scene, T, 1000u + i);
    keyframes.push_back({i, transformCloud(features.edges, T), transformCloud(features.planes, T)});
  }
  LocalMap map;
  int next = 0;
  for (; next < 25; ++next) map.addKeyframe(keyframes[next]);
  double points = 0;
  for (auto _ : state) {
    const KeyframeFeatures& k = keyframes[next % 26];
    map.addKeyframe(next++, k.edges_world, k.planes_world);
    points = static_cast<double>(k.edges_world.size() + k.planes_world.size());
  }
  state.counters["points"] = points;
  state.counters["map_points"] = static_cast<double>(map.edges().size() + map.planes().size());
}
BENCHMARK(BM_AddKeyframe)->Unit(benchmark::kMicrosecond);

// ---- knn: voxel map vs nanoflann over the same planar map points ----

struct CloudAdaptor {
  const PointCloud& points;
  std::size_t kdtree_get_point_count() const { return points.size(); }
  float kdtree_get_pt(std::size_t i, std::size_t d) const { return points[i](static_cast<int>(d)); }
  template <class Box>
  bool kdtree_get_bbox(Box&) const { return false; }
};
using StaticTree = nanoflann::KDTreeSingleIndexAdaptor<
    nanoflann::L2_Simple_Adaptor<float, CloudAdaptor>, CloudAdaptor, 3>;

PointCloud queriesInWorld(const Fixture& f) { return transformCloud(f.features.planes, f.truth); }

void BM_KnnVoxelMap(benchmark::State& state) {
  const Fixture& f = fixture();
  const PointCloud queries = queriesInWorld(f);
  for (auto _ : state) {
    for (const auto& q : queries) benchmark::DoNotOptimize(f.map.planes().knn(q.cast<double>(), 5));
  }
  state.counters["map_points"] = static_cast<double>(f.map.planes().size());
}
BENCHMARK(BM_KnnVoxelMap)->Unit(benchmark::kMicrosecond);

/// What the original does per scan: build a kd-tree over the map, then query it.
/// Arg: 1 = include the tree build, 0 = queries only.
void BM_KnnNanoflannStatic(benchmark::State& state) {
  const Fixture& f = fixture();
  const PointCloud map_points = f.map.planes().points();
  const PointCloud queries = queriesInWorld(f);
  const CloudAdaptor adaptor{map_points};
  auto tree = std::make_unique<StaticTree>(3, adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(10));
  tree->buildIndex();
  std::uint32_t indices[5];
  float distances[5];
  for (auto _ : state) {
    if (state.range(0) != 0) {
      tree = std::make_unique<StaticTree>(3, adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(10));
      tree->buildIndex();
    }
    for (const auto& q : queries) {
      benchmark::DoNotOptimize(tree->knnSearch(q.data(), 5, indices, distances));
    }
  }
}
BENCHMARK(BM_KnnNanoflannStatic)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

/// nanoflann's dynamic kd-tree (incremental, but no merging of keyframes into leaves, so it
/// holds every keyframe point): Arg 0 = cost of adding one keyframe's planar points to a
/// 25-keyframe index, Arg 1 = the 2000 queries against it.
void BM_NanoflannDynamic(benchmark::State& state) {
  const Fixture& f = fixture();
  PointCloud all;
  std::vector<std::size_t> starts;
  for (int i = 0; i <= 25; ++i) {
    const Pose T = test_scene::poseAlong(i);
    starts.push_back(all.size());
    const PointCloud planes = transformCloud(test_scene::scan(f.scene, T, 1000u + i).planes, T);
    all.insert(all.end(), planes.begin(), planes.end());
  }
  starts.push_back(all.size());
  PointCloud indexed;  // the dataset grows as keyframes are added, as the index expects
  indexed.reserve(all.size());
  const CloudAdaptor adaptor{indexed};
  using DynamicTree = nanoflann::KDTreeSingleIndexDynamicAdaptor<
      nanoflann::L2_Simple_Adaptor<float, CloudAdaptor>, CloudAdaptor, 3>;
  const PointCloud queries = queriesInWorld(f);
  std::uint32_t indices[5];
  float distances[5];
  for (auto _ : state) {
    state.PauseTiming();
    indexed.assign(all.begin(), all.begin() + starts[25]);
    DynamicTree tree(3, adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(10), all.size());
    state.ResumeTiming();
    if (state.range(0) == 0) {
      indexed.insert(indexed.end(), all.begin() + starts[25], all.end());
      tree.addPoints(starts[25], starts[26] - 1);
    } else {
      for (const auto& q : queries) {
        nanoflann::KNNResultSet<float, std::uint32_t> result(5);
        result.init(indices, distances);
        tree.findNeighbors(result, q.data(), nanoflann::SearchParams());
        benchmark::DoNotOptimize(distances[0]);
      }
    }
  }
  state.counters["index_points"] = static_cast<double>(starts[25]);
}
BENCHMARK(BM_NanoflannDynamic)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

// ---- Ceres: one cost function per correspondence vs one for the whole scan ----

class PoseManifold : public ceres::Manifold {
 public:
  int AmbientSize() const override { return 7; }
  int TangentSize() const override { return 6; }
  bool Plus(const double* x, const double* d, double* out) const override {
    const Eigen::Quaterniond q =
        (Eigen::Quaterniond(x + 3) * so3::exp<double>(Eigen::Vector3d(d[3], d[4], d[5]))).normalized();
    for (int i = 0; i < 3; ++i) out[i] = x[i] + d[i];
    Eigen::Map<Eigen::Quaterniond>(out + 3) = q;
    return true;
  }
  bool PlusJacobian(const double*, double* J) const override {
    Eigen::Map<Eigen::Matrix<double, 7, 6, Eigen::RowMajor>> m(J);
    m.setZero();
    m.topRows<6>().setIdentity();
    return true;
  }
  bool Minus(const double*, const double*, double*) const override { return false; }
  bool MinusJacobian(const double*, double*) const override { return false; }
};

/// Arg: 0 = one factor per correspondence, 1 = one ScanMatchFactor. Fixed 5 LM iterations.
void BM_CeresSolve(benchmark::State& state) {
  const Fixture& f = fixture();
  const Pose guess = test_scene::perturb(f.truth, 0.05, 0.5 * kDeg);
  const Correspondences c = findCorrespondences(f.map, f.features.edges, f.features.planes, guess);
  for (auto _ : state) {
    double x[7] = {guess.translation().x(), guess.translation().y(), guess.translation().z()};
    Eigen::Map<Eigen::Quaterniond>(x + 3) = Eigen::Quaterniond(guess.linear());
    ceres::Problem problem;
    problem.AddParameterBlock(x, 7, new PoseManifold);
    if (state.range(0) == 0) {
      for (const auto& l : c.lines) problem.AddResidualBlock(new PointToLineFactor(l, Pose::Identity(), 0.05), nullptr, x);
      for (const auto& p : c.planes) problem.AddResidualBlock(new PointToPlaneFactor(p, Pose::Identity(), 0.05), nullptr, x);
    } else {
      problem.AddResidualBlock(new ScanMatchFactor(c, Pose::Identity(), 0.05), nullptr, x);
    }
    ceres::Solver::Options options;
    options.max_num_iterations = 5;
    options.function_tolerance = 0.0;
    options.gradient_tolerance = 0.0;
    options.parameter_tolerance = 0.0;
    ceres::Solver::Summary summary;
    ceres::Solve(options, &problem, &summary);
    benchmark::DoNotOptimize(x);
  }
  state.counters["residual_blocks"] = state.range(0) == 0 ? static_cast<double>(c.size()) : 1.0;
}
BENCHMARK(BM_CeresSolve)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace liosam::registration

BENCHMARK_MAIN();
