// Decoding a VLP-16-size sweep (16 rings x 1800 columns = 28800 points) in each layout.
#include <cmath>

#include <benchmark/benchmark.h>

#include "liosam/io/pointcloud2_decoder.hpp"
#include "liosam/io/pointcloud2_encoder.hpp"

namespace {

using liosam::io::CloudLayout;

sensor_msgs::PointCloud2 vlp16Cloud(CloudLayout layout) {
  liosam::LidarScan scan;
  scan.stamp = 1700000000.0;
  scan.has_ring = scan.has_time = true;
  for (int col = 0; col < 1800; ++col) {
    const double azimuth = 2.0 * M_PI * col / 1800.0;
    for (int ring = 0; ring < 16; ++ring) {
      const double elevation = (-15.0 + 2.0 * ring) * M_PI / 180.0;
      const double range = 5.0 + 10.0 * std::fabs(std::sin(3.0 * azimuth));
      liosam::LidarPoint p;
      p.x = static_cast<float>(range * std::cos(elevation) * std::cos(azimuth));
      p.y = static_cast<float>(range * std::cos(elevation) * std::sin(azimuth));
      p.z = static_cast<float>(range * std::sin(elevation));
      p.intensity = static_cast<float>((col + ring) % 256);
      p.ring = ring;
      p.time = static_cast<float>(0.1 * col / 1800.0);
      scan.points.push_back(p);
    }
  }
  return liosam::io::encodeCloud(scan, layout, "velodyne");
}

void BM_DecodeVlp16(benchmark::State& state) {
  const auto layout = static_cast<CloudLayout>(state.range(0));
  const sensor_msgs::PointCloud2 msg = vlp16Cloud(layout);
  for (auto _ : state) {
    liosam::io::DecodedCloud cloud = liosam::io::decodeCloud(msg, "/points_raw");
    benchmark::DoNotOptimize(cloud.scan.points.data());
  }
  state.SetLabel(liosam::io::toString(layout));
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(msg.width));
}
BENCHMARK(BM_DecodeVlp16)
    ->Arg(static_cast<int>(CloudLayout::Velodyne))
    ->Arg(static_cast<int>(CloudLayout::Ouster))
    ->Arg(static_cast<int>(CloudLayout::Hesai))
    ->Arg(static_cast<int>(CloudLayout::XYZI))
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
