#include "liosam/io/prefetching_reader.hpp"

#include <cstdio>
#include <unistd.h>
#include <string>
#include <variant>
#include <vector>

#include <gtest/gtest.h>

#include "liosam/io/bag_reader.hpp"
#include "liosam/io/bag_writer.hpp"

namespace liosam::io {
namespace {

std::string tempPath(const std::string& name) {
  return ::testing::TempDir() + "liosam_io_prefetch_" + std::to_string(::getpid()) + "_" + name;
}

/// 2 s of 200 Hz IMU, 10 Hz clouds of `points` points (the first point's x = the scan index).
void writeBag(const std::string& path, std::size_t points) {
  BagWriter w(path);
  for (int i = 0; i < 400; ++i) {
    ImuSample s;
    s.t = 50.0 + 0.005 * i;
    s.gyro = Vec3(0.001 * i, 0.0, 0.0);
    s.acc = Vec3(0.0, 0.0, 9.81);
    w.writeImu("/imu", s);
  }
  for (int k = 0; k < 20; ++k) {
    LidarScan scan;
    scan.stamp = 50.0 + 0.1 * k;
    scan.has_ring = scan.has_time = true;
    for (std::size_t i = 0; i < points; ++i) {
      scan.points.push_back({static_cast<float>(k), 1.f, static_cast<float>(i), 5.f, 1e-5f * i,
                             static_cast<std::int32_t>(i % 16)});
    }
    w.writeCloud("/points", scan, CloudLayout::Velodyne);
  }
}

/// What identifies a message in these bags: its stamp, kind and content marker.
struct Seen {
  double stamp;
  std::size_t kind;
  double marker;
  bool operator==(const Seen& o) const {
    return stamp == o.stamp && kind == o.kind && marker == o.marker;
  }
};

Seen seen(const SensorMessage& m) {
  double marker = 0.0;
  if (const auto* imu = std::get_if<ImuSample>(&m.data)) marker = imu->gyro.x();
  if (const auto* scan = std::get_if<LidarScan>(&m.data)) marker = scan->points.at(0).x;
  return {m.stamp(), m.data.index(), marker};
}

std::vector<Seen> readPlain(const std::string& path) {
  BagReader bag(path);
  bag.selectTopics({"imu", "points"});
  std::vector<Seen> out;
  while (auto m = bag.next()) out.push_back(seen(*m));
  return out;
}

TEST(PrefetchingReader, DeliversTheReadersMessagesInTheReadersOrder) {
  const std::string path = tempPath("stream.bag");
  writeBag(path, 300);
  const std::vector<Seen> plain = readPlain(path);
  ASSERT_EQ(plain.size(), 420u);
  for (std::size_t capacity : {1u, 3u, 64u, 1000u}) {
    SCOPED_TRACE(capacity);
    BagReader bag(path);
    bag.selectTopics({"imu", "points"});
    std::vector<Seen> ahead;
    {
      PrefetchingReader<SensorMessage> reader([&] { return bag.next(); }, capacity);
      while (auto m = reader.next()) ahead.push_back(seen(*m));
      EXPECT_FALSE(reader.next());  // the end stays the end
    }
    EXPECT_EQ(ahead, plain);
    EXPECT_EQ(bag.stats().imu, 400u);
    EXPECT_EQ(bag.stats().clouds, 20u);
  }
  std::remove(path.c_str());
}

TEST(PrefetchingReader, StopsMidStreamAndHandsTheBagBack) {
  const std::string path = tempPath("stop.bag");
  writeBag(path, 300);
  BagReader bag(path);
  bag.selectTopics({"imu", "points"});
  PrefetchingReader<SensorMessage> reader([&] { return bag.next(); }, 4);
  for (int i = 0; i < 10; ++i) ASSERT_TRUE(reader.next());
  reader.stop();
  EXPECT_FALSE(reader.next());
  // Read ahead by at most the capacity and the message in hand when stop() came.
  const ReadStats& stats = bag.stats();
  EXPECT_GE(stats.imu + stats.clouds, 10u);
  EXPECT_LE(stats.imu + stats.clouds, 10u + 4u + 1u);
  std::remove(path.c_str());
}

TEST(PrefetchingReader, RethrowsTheReadersErrorAfterTheMessagesBeforeIt) {
  const std::string path = tempPath("bad.bag");
  {
    BagWriter w(path);
    ImuSample s;
    s.acc = Vec3(0.0, 0.0, 9.81);
    for (int i = 0; i < 5; ++i) {
      s.t = 10.0 + 0.01 * i;
      w.writeImu("/imu", s);
    }
    s.t = 10.05;
    s.gyro.x() = std::numeric_limits<double>::quiet_NaN();
    w.writeImu("/imu", s);
  }
  ReaderOptions strict;
  strict.skip_bad_messages = false;
  strict.reorder_window = 0.0;
  BagReader bag(path, strict);
  bag.selectTopics({"imu"});
  PrefetchingReader<SensorMessage> reader([&] { return bag.next(); });
  int delivered = 0;
  try {
    while (reader.next()) ++delivered;
    ADD_FAILURE() << "no BagError for the NaN sample";
  } catch (const BagError& e) {
    EXPECT_NE(std::string(e.what()).find("imu"), std::string::npos) << e.what();
  }
  EXPECT_EQ(delivered, 5);
  std::remove(path.c_str());
}

}  // namespace
}  // namespace liosam::io
