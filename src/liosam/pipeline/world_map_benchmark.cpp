// Building the saved full-cloud map (map_cloud.pcd) from a run's keyframe clouds: the part of
// a run that comes after the last scan.
//
//   world_map_benchmark --run DIR   DIR is a `liosam run` output folder: its keyframe_clouds.bin,
//                                   keyframes.tum and the config named in summary.json
//
// The clouds are read into memory once; each iteration builds the map from them.
#include <cstring>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>
#include <nlohmann/json.hpp>

#include "liosam/core/config.hpp"
#include "liosam/output/keyframe_cloud_file.hpp"
#include "liosam/output/trajectory_file.hpp"
#include "liosam/pipeline/world_map.hpp"

namespace {

struct RunClouds {
  std::vector<liosam::KeyframeCloud> clouds;
  std::vector<liosam::Pose> T_world_lidar;  // by record
  double leaf = 0.2;
};

RunClouds load(const std::string& dir) {
  std::ifstream summary_file(dir + "/summary.json");
  const nlohmann::json summary = nlohmann::json::parse(summary_file);
  const liosam::Config config = liosam::loadConfig(summary.at("config").get<std::string>());
  const liosam::Trajectory keyframes = liosam::readTrajectory(dir + "/keyframes.tum");
  RunClouds run;
  run.leaf = config.output.map_leaf;
  liosam::KeyframeCloudReader reader(dir + "/keyframe_clouds.bin");
  liosam::KeyframeCloud record;
  while (reader.next(&record)) {
    if (record.id < 0 || static_cast<std::size_t>(record.id) >= keyframes.size()) continue;
    run.T_world_lidar.push_back(keyframes[static_cast<std::size_t>(record.id)].pose *
                                config.extrinsic.T_imu_lidar);
    run.clouds.push_back(record);
  }
  return run;
}

RunClouds& run() {
  static RunClouds loaded;
  return loaded;
}

void BM_WorldMapFromRun(benchmark::State& state) {
  const RunClouds& r = run();
  std::size_t points = 0;
  for (const auto& c : r.clouds) points += c.points.size();
  std::size_t voxels = 0;
  for (auto _ : state) {
    liosam::pipeline::WorldMap map(r.leaf);
    for (std::size_t i = 0; i < r.clouds.size(); ++i) map.add(r.clouds[i].points, r.T_world_lidar[i]);
    voxels = map.size();
    benchmark::DoNotOptimize(map.takePoints());
  }
  state.counters["keyframes"] = static_cast<double>(r.clouds.size());
  state.counters["points"] = static_cast<double>(points);
  state.counters["voxels"] = static_cast<double>(voxels);
  state.counters["ns_per_point"] = benchmark::Counter(
      static_cast<double>(points), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

}  // namespace

int main(int argc, char** argv) {
  std::string dir;
  std::vector<char*> rest;
  for (int i = 0; i < argc; ++i) {
    if (std::strcmp(argv[i], "--run") == 0 && i + 1 < argc) {
      dir = argv[++i];
    } else {
      rest.push_back(argv[i]);
    }
  }
  if (dir.empty()) {
    std::cerr << "usage: world_map_benchmark --run DIR [benchmark flags]  (DIR: a liosam run's output folder)\n";
    return 2;
  }
  run() = load(dir);
  benchmark::RegisterBenchmark("BM_WorldMapFromRun", BM_WorldMapFromRun)->Unit(benchmark::kMillisecond);
  int rest_argc = static_cast<int>(rest.size());
  benchmark::Initialize(&rest_argc, rest.data());
  benchmark::RunSpecifiedBenchmarks();
  return 0;
}
