// Replays a deterministic set of random and mutated inputs through the fuzzer's entry point,
// so every CI run exercises it (the real fuzzer: scripts/fuzz_pointcloud2.sh).
#include <cstdint>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "liosam/io/fuzz_cloud_bytes.hpp"
#include "liosam/io/pointcloud2_decoder.hpp"
#include "liosam/io/pointcloud2_encoder.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace liosam::io {
namespace {

LidarScan seedScan() {
  LidarScan scan;
  scan.stamp = 1234.5;
  scan.has_ring = scan.has_time = true;
  for (int i = 0; i < 24; ++i) {
    scan.points.push_back({0.5f * i, -0.25f * i, 1.f, 3.f * i, 4e-3f * i, i % 16});
  }
  return scan;
}

// Runs one input through the entry point and the checked decode; counts clean decodes.
std::size_t replay(const std::vector<std::uint8_t>& bytes) {
  LLVMFuzzerTestOneInput(bytes.data(), bytes.size());
  const FuzzOutcome outcome = runFuzzInput(bytes.data(), bytes.size());
  EXPECT_TRUE(outcome.consistent);
  return outcome.decoded ? 1 : 0;
}

TEST(FuzzPointCloud2, FormatRoundTripsRealLayouts) {
  for (CloudLayout layout :
       {CloudLayout::Velodyne, CloudLayout::Ouster, CloudLayout::Hesai, CloudLayout::XYZI}) {
    const sensor_msgs::PointCloud2 msg = encodeCloud(seedScan(), layout, "l");
    const std::vector<std::uint8_t> bytes = fuzzBytesFromCloud(msg);
    const sensor_msgs::PointCloud2 back = cloudFromFuzzBytes(bytes.data(), bytes.size());
    EXPECT_EQ(back.fields.size(), msg.fields.size());
    EXPECT_EQ(back.data, msg.data);
    EXPECT_EQ(back.row_step, msg.row_step);
    EXPECT_EQ(decodeCloud(back, "/t").scan.points.size(), 24u);
  }
}

TEST(FuzzPointCloud2, RandomInputsNeverBreakTheDecoder) {
  std::mt19937_64 rng(20240611);
  std::size_t decoded = 0;
  for (int i = 0; i < 20000; ++i) {
    std::vector<std::uint8_t> bytes(rng() % 700);
    for (auto& b : bytes) b = static_cast<std::uint8_t>(rng());
    decoded += replay(bytes);
  }
  // Nearly all random field tables are rejected; the mutations below reach the decode loop.
  EXPECT_LT(decoded, 20000u);
}

TEST(FuzzPointCloud2, MutatedRealCloudsNeverBreakTheDecoder) {
  std::mt19937_64 rng(77);
  std::size_t decoded = 0, total = 0;
  for (CloudLayout layout :
       {CloudLayout::Velodyne, CloudLayout::Ouster, CloudLayout::Hesai, CloudLayout::XYZI}) {
    const std::vector<std::uint8_t> seed =
        fuzzBytesFromCloud(encodeCloud(seedScan(), layout, "l"));
    for (int i = 0; i < 5000; ++i) {
      std::vector<std::uint8_t> bytes = seed;
      const int mutations = 1 + static_cast<int>(rng() % 4);
      for (int m = 0; m < mutations; ++m) {
        switch (rng() % 4) {
          case 0:  // flip a byte anywhere
            bytes[rng() % bytes.size()] ^= static_cast<std::uint8_t>(1 + rng() % 255);
            break;
          case 1:  // change a header byte (field table, sizes)
            bytes[rng() % std::min<std::size_t>(bytes.size(), 48)] =
                static_cast<std::uint8_t>(rng());
            break;
          case 2:  // cut the data
            bytes.resize(rng() % bytes.size() + 1);
            break;
          default:  // write a float NaN/Inf pattern somewhere
            bytes[rng() % bytes.size()] = 0xFF;
            bytes[rng() % bytes.size()] = 0x7F;
        }
      }
      decoded += replay(bytes);
      ++total;
    }
  }
  EXPECT_GT(decoded, total / 10);  // the decode loop, not just the checks, was exercised
  EXPECT_LT(decoded, total);       // and so were the rejections
}

}  // namespace
}  // namespace liosam::io
