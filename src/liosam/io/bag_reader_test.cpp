#include "liosam/io/bag_reader.hpp"

#include <cmath>
#include <cstdio>
#include <unistd.h>
#include <filesystem>
#include <fstream>
#include <functional>

#include <gtest/gtest.h>
#include <rosbag/bag.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/PointCloud2.h>
#include <sensor_msgs/Temperature.h>

#include "liosam/io/bag_writer.hpp"
#include "liosam/io/pointcloud2_encoder.hpp"
#include "liosam/io/ros_time.hpp"

namespace liosam::io {
namespace {

namespace fs = std::filesystem;

std::string tempPath(const std::string& name) {
  return ::testing::TempDir() + "liosam_io_reader_" + std::to_string(::getpid()) + "_" + name;
}

LidarScan makeScan(double stamp, std::size_t n) {
  LidarScan scan;
  scan.stamp = stamp;
  scan.frame_id = "lidar";
  scan.has_ring = scan.has_time = true;
  for (std::size_t i = 0; i < n; ++i) {
    const float f = static_cast<float>(i);
    scan.points.push_back({1.f + f, 2.f - 0.5f * f, 0.25f * f, 10.f + f, 1e-3f * f,
                           static_cast<std::int32_t>(i % 32)});
  }
  return scan;
}

ImuSample makeImu(double t, bool with_orientation) {
  ImuSample s;
  s.t = t;
  s.gyro = Vec3(0.01 * t, -0.02, 0.03);
  s.acc = Vec3(0.1, 0.2, 9.8 + 0.001 * t);
  if (with_orientation) s.orientation = Quat(Eigen::AngleAxisd(0.1 * t, Vec3(1, 2, 3).normalized()));
  return s;
}

void expectThrowsWith(const std::function<void()>& f, const std::string& needle) {
  try {
    f();
    ADD_FAILURE() << "no BagError, expected one mentioning '" << needle << "'";
  } catch (const BagError& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

std::vector<SensorMessage> readAll(BagReader& reader) {
  std::vector<SensorMessage> out;
  while (auto m = reader.next()) out.push_back(std::move(*m));
  return out;
}

// The bag every round-trip test reads: four cloud layouts, both IMU kinds and both GPS kinds.
class RoundTrip : public ::testing::Test {
 protected:
  void SetUp() override {
    path_ = tempPath("roundtrip.bag");
    BagWriter w(path_);
    for (int i = 0; i < 20; ++i) w.writeImu("/imu_raw", makeImu(100.0 + 0.01 * i, i % 2 == 0));
    w.writeCloud("/velodyne_points", makeScan(100.02, 50), CloudLayout::Velodyne);
    w.writeCloud("/os_cloud_node/points", makeScan(100.04, 50), CloudLayout::Ouster);
    w.writeCloud("/hesai/pandar", makeScan(100.06, 50), CloudLayout::Hesai);
    LidarScan plain = makeScan(100.08, 50);
    plain.has_ring = plain.has_time = false;
    w.writeCloud("/livox/points", plain, CloudLayout::XYZI);
    nav_.t = 100.05;
    nav_.status = GpsFix::Status::GbasFix;
    nav_.value = Vec3(48.137154, 11.576124, 519.5);
    nav_.covariance << 1.0, 0.1, 0.0, 0.1, 2.0, 0.2, 0.0, 0.2, 4.0;
    w.writeNavSatFix("/gps/fix", nav_);
    local_ = nav_;
    local_.t = 100.15;
    local_.kind = GpsFix::Kind::Local;
    local_.status = GpsFix::Status::Fix;
    local_.value = Vec3(10.5, -3.25, 0.75);
    w.writeGpsOdometry("/odometry/gps", local_);
  }
  void TearDown() override { std::remove(path_.c_str()); }

  std::string path_;
  GpsFix nav_, local_;
};

TEST_F(RoundTrip, ListsTopicsWithTypesCountsAndTimes) {
  BagReader reader(path_);
  const std::vector<TopicInfo> topics = reader.topics();
  ASSERT_EQ(topics.size(), 7u);
  EXPECT_EQ(topics[0].name, "/gps/fix");
  EXPECT_EQ(topics[0].type, "sensor_msgs/NavSatFix");
  EXPECT_EQ(topics[2].name, "/imu_raw");
  EXPECT_EQ(topics[2].type, "sensor_msgs/Imu");
  EXPECT_EQ(topics[2].count, 20u);
  EXPECT_NEAR(topics[2].first_time, 100.0, 1e-9);
  EXPECT_NEAR(topics[2].last_time, 100.19, 1e-9);
  EXPECT_EQ(topics[6].name, "/velodyne_points");
  EXPECT_EQ(topics[6].type, "sensor_msgs/PointCloud2");
  EXPECT_NEAR(reader.startTime(), 100.0, 1e-9);
  EXPECT_NEAR(reader.endTime(), 100.19, 1e-9);
}

TEST_F(RoundTrip, DeliversEveryFieldInStampOrder) {
  BagReader reader(path_);
  reader.selectTopics({"imu_raw", "/velodyne_points", "os_cloud_node/points", "/hesai/pandar",
                       "livox/points", "/gps/fix", "odometry/gps"});
  EXPECT_NEAR(reader.currentTime(), 100.0, 1e-9);
  const std::vector<SensorMessage> all = readAll(reader);
  ASSERT_EQ(all.size(), 26u);
  for (std::size_t i = 1; i < all.size(); ++i) EXPECT_LE(all[i - 1].stamp(), all[i].stamp());
  EXPECT_NEAR(reader.currentTime(), 100.19, 1e-9);
  int imu_index = 0;
  for (const SensorMessage& m : all) {
    if (const auto* s = std::get_if<ImuSample>(&m.data)) {
      EXPECT_EQ(m.topic, "imu_raw");  // as requested
      const ImuSample e = makeImu(100.0 + 0.01 * imu_index, imu_index % 2 == 0);
      EXPECT_NEAR(s->t, e.t, 1e-9);
      EXPECT_TRUE(s->gyro.isApprox(e.gyro, 1e-15));
      EXPECT_TRUE(s->acc.isApprox(e.acc, 1e-15));
      ASSERT_EQ(s->orientation.has_value(), e.orientation.has_value());
      if (e.orientation) EXPECT_LT(s->orientation->angularDistance(*e.orientation), 1e-12);
      ++imu_index;
    } else if (const auto* scan = std::get_if<LidarScan>(&m.data)) {
      const bool plain = m.topic == "livox/points";
      LidarScan e = makeScan(0.0, 50);
      EXPECT_EQ(scan->frame_id, "lidar");
      EXPECT_EQ(scan->has_ring, !plain);
      EXPECT_EQ(scan->has_time, !plain);
      ASSERT_EQ(scan->points.size(), 50u) << m.topic;
      for (std::size_t i = 0; i < 50; ++i) {
        const LidarPoint& a = scan->points[i];
        EXPECT_EQ(a.x, e.points[i].x);
        EXPECT_EQ(a.y, e.points[i].y);
        EXPECT_EQ(a.z, e.points[i].z);
        EXPECT_EQ(a.intensity, e.points[i].intensity);
        EXPECT_EQ(a.ring, plain ? -1 : e.points[i].ring);
        if (plain) {
          EXPECT_TRUE(std::isnan(a.time));
        } else {
          EXPECT_NEAR(a.time, e.points[i].time, 1e-6) << m.topic;
        }
      }
      const double expected_stamp = m.topic == "/velodyne_points"        ? 100.02
                                    : m.topic == "os_cloud_node/points" ? 100.04
                                    : m.topic == "/hesai/pandar"        ? 100.06
                                                                        : 100.08;
      EXPECT_NEAR(scan->stamp, expected_stamp, 1e-9) << m.topic;
    } else {
      const auto& fix = std::get<GpsFix>(m.data);
      const GpsFix& e = m.topic == "/gps/fix" ? nav_ : local_;
      EXPECT_EQ(fix.kind, e.kind);
      EXPECT_EQ(fix.status, e.status);
      EXPECT_NEAR(fix.t, e.t, 1e-9);
      EXPECT_EQ(fix.value, e.value);
      EXPECT_EQ(fix.covariance, e.covariance);
    }
  }
  EXPECT_EQ(imu_index, 20);
  const ReadStats& st = reader.stats();
  EXPECT_EQ(st.imu, 20u);
  EXPECT_EQ(st.clouds, 4u);
  EXPECT_EQ(st.gps, 2u);
  EXPECT_EQ(st.cloud_points_in, 200u);
  EXPECT_EQ(st.skipped_bad + st.backwards_stamps + st.late + st.zero_stamps, 0u);
}

TEST_F(RoundTrip, RestartsWithAnotherSelection) {
  BagReader reader(path_);
  reader.selectTopics({"/gps/fix"});
  EXPECT_EQ(readAll(reader).size(), 1u);
  reader.selectTopics({"imu_raw", "gps/fix"});
  EXPECT_EQ(readAll(reader).size(), 21u);
  EXPECT_EQ(reader.stats().imu, 20u);
}

TEST_F(RoundTrip, MissingOrUnsupportedTopicNamesWhatTheBagHas) {
  BagReader reader(path_);
  expectThrowsWith([&] { reader.selectTopics({"imu_raw", "/points_raw"}); },
                   "has no topic '/points_raw'; it has: /gps/fix (sensor_msgs/NavSatFix)");
  expectThrowsWith([&] { reader.next(); }, "before selectTopics");
}

TEST(BagReader, RejectsUnsupportedTopicType) {
  const std::string path = tempPath("temperature.bag");
  {
    rosbag::Bag bag(path, rosbag::bagmode::Write);
    sensor_msgs::Temperature t;
    t.header.stamp = ros::Time(5, 0);
    bag.write("/temp", t.header.stamp, t);
  }
  BagReader reader(path);
  expectThrowsWith([&] { reader.selectTopics({"temp"}); }, "'/temp' is sensor_msgs/Temperature");
  std::remove(path.c_str());
}

TEST(BagReader, ExplainsFilesThatAreNotBags) {
  expectThrowsWith([] { BagReader r(tempPath("does_not_exist.bag")); }, "no such file");
  expectThrowsWith([] { BagReader r(::testing::TempDir()); }, "is a directory");
  const std::string text = tempPath("text.bag");
  std::ofstream(text) << "hello, not a bag\n";
  expectThrowsWith([&] { BagReader r(text); }, "is not a ROS1 bag");
  std::ofstream(text, std::ios::trunc) << "SQLite format 3";
  expectThrowsWith([&] { BagReader r(text); }, "ROS2");
  std::ofstream(text, std::ios::trunc);  // empty file
  expectThrowsWith([&] { BagReader r(text); }, "is not a ROS1 bag");
  std::remove(text.c_str());
}

// Cutting a bag anywhere must give a BagError (at open or while reading), never a crash or a
// silent success with all messages.
TEST(BagReader, TruncatedBagGivesClearError) {
  const std::string full = tempPath("full.bag");
  {
    BagWriter w(full);
    for (int i = 0; i < 200; ++i) w.writeImu("/imu", makeImu(10.0 + 0.005 * i, true));
    for (int i = 0; i < 10; ++i) {
      w.writeCloud("/points", makeScan(10.0 + 0.1 * i, 2000), CloudLayout::Velodyne);
    }
  }
  std::ifstream in(full, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string cut = tempPath("cut.bag");
  for (double fraction : {0.01, 0.1, 0.33, 0.5, 0.77, 0.99}) {
    SCOPED_TRACE(fraction);
    const auto size = static_cast<std::size_t>(fraction * static_cast<double>(bytes.size()));
    std::ofstream(cut, std::ios::binary | std::ios::trunc).write(bytes.data(),
                                                                 static_cast<std::streamsize>(size));
    try {
      BagReader reader(cut);
      reader.selectTopics({"imu", "points"});
      readAll(reader);
      ADD_FAILURE() << "a bag cut at " << size << " of " << bytes.size() << " bytes was read";
    } catch (const BagError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(cut), std::string::npos) << what;
      EXPECT_TRUE(what.find("unindexed") != std::string::npos ||
                  what.find("truncated or corrupt") != std::string::npos)
          << what;
    }
  }
  std::remove(full.c_str());
  std::remove(cut.c_str());
}

// Flipped bytes anywhere: the reader delivers what it can or throws BagError, never crashes.
TEST(BagReader, CorruptBytesGiveBagErrorOrData) {
  const std::string full = tempPath("intact.bag");
  {
    BagWriter w(full);
    for (int i = 0; i < 200; ++i) w.writeImu("/imu", makeImu(10.0 + 0.005 * i, i % 3 == 0));
    for (int i = 0; i < 10; ++i) {
      w.writeCloud("/points", makeScan(10.0 + 0.1 * i, 500), CloudLayout::Ouster);
    }
  }
  std::ifstream in(full, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string bad = tempPath("corrupt.bag");
  std::size_t threw = 0;
  for (std::size_t k = 0; k < 40; ++k) {
    std::string corrupt = bytes;
    for (std::size_t j = 0; j < 8; ++j) corrupt[(k * 7919 + j * 104729) % corrupt.size()] ^= 0x5A;
    std::ofstream(bad, std::ios::binary | std::ios::trunc)
        .write(corrupt.data(), static_cast<std::streamsize>(corrupt.size()));
    try {
      BagReader reader(bad);
      reader.selectTopics({"imu", "points"});
      readAll(reader);
    } catch (const BagError&) {
      ++threw;
    }
  }
  EXPECT_GT(threw, 0u);  // the first case hits the '#ROSBAG' line
  std::remove(full.c_str());
  std::remove(bad.c_str());
}

sensor_msgs::Imu rosImu(double stamp) {
  sensor_msgs::Imu msg;
  msg.header.stamp = toRosTime(stamp);
  msg.orientation_covariance[0] = -1.0;
  msg.linear_acceleration.z = 9.81;
  return msg;
}

// Record times as a real recorder sees them: IMU at its stamp, each sweep 0.15 s after its
// stamp (it is published when complete), one IMU sample recorded out of order.
TEST(BagReader, ReordersByHeaderStamp) {
  const std::string path = tempPath("out_of_order.bag");
  {
    rosbag::Bag bag(path, rosbag::bagmode::Write);
    for (int i = 0; i < 100; ++i) {
      const double t = 50.0 + 0.01 * i;
      const double record = i == 40 ? t + 0.3 : t;  // sample 40 arrives 0.3 s late
      bag.write("/imu", toRosTime(record), rosImu(t));
    }
    for (int k = 0; k < 9; ++k) {
      const double t = 50.0 + 0.1 * k;
      bag.write("/points", toRosTime(t + 0.15),
                encodeCloud(makeScan(t, 10), CloudLayout::Velodyne, "lidar"));
    }
  }
  BagReader reader(path);
  reader.selectTopics({"imu", "points"});
  const std::vector<SensorMessage> all = readAll(reader);
  ASSERT_EQ(all.size(), 109u);
  for (std::size_t i = 1; i < all.size(); ++i) {
    EXPECT_LE(all[i - 1].stamp(), all[i].stamp()) << i;
  }
  // A cloud and an IMU sample share stamp 50.1: the one read first from the bag comes first.
  EXPECT_EQ(reader.stats().late, 0u);
  EXPECT_EQ(reader.stats().backwards_stamps, 1u);  // sample 41 was stored before sample 40
  std::remove(path.c_str());
}

// A clock stepped back: interleaving the repeated stretch with the one already read would
// give the estimator two histories at once, so it is skipped until the stamps catch up.
TEST(BagReader, SkipsAClockStepBackUntilTheStampsCatchUp) {
  const std::string path = tempPath("backwards.bag");
  {
    rosbag::Bag bag(path, rosbag::bagmode::Write);
    for (int i = 0; i < 400; ++i) {
      const double record = 20.0 + 0.01 * i;
      const double stamp = i >= 200 ? record - 1.5 : record;  // clock jumps back 1.5 s
      bag.write("/imu", toRosTime(record), rosImu(stamp));
    }
  }
  BagReader reader(path);
  reader.selectTopics({"/imu"});
  const std::vector<SensorMessage> all = readAll(reader);
  EXPECT_EQ(reader.stats().backwards_stamps, 1u);  // one jump back
  // Stamps 20.50.. are skipped until they pass the newest (21.99) again.
  const std::size_t skipped = reader.stats().rewound;  // i = 200..348 (349 is at the limit)
  EXPECT_GE(skipped, 149u);
  EXPECT_LE(skipped, 150u);
  EXPECT_EQ(reader.stats().skipped_bad, skipped);
  EXPECT_EQ(all.size(), 400u - skipped);
  for (std::size_t i = 1; i < all.size(); ++i) EXPECT_LE(all[i - 1].stamp(), all[i].stamp()) << i;
  EXPECT_EQ(reader.stats().late, 0u);
  std::remove(path.c_str());
}

// One scan stamped 5 s in the future is skipped; a clock that steps forward for good loses
// only its first message.
TEST(BagReader, SkipsAStampThatJumpsAheadOfItsArrival) {
  const std::string path = tempPath("ahead.bag");
  {
    rosbag::Bag bag(path, rosbag::bagmode::Write);
    for (int i = 0; i < 100; ++i) {
      const double record = 30.0 + 0.01 * i;
      bag.write("/imu", toRosTime(record), rosImu(i == 40 ? record + 5.0 : record));
      bag.write("/imu_step", toRosTime(record), rosImu(i >= 60 ? record + 3.0 : record));
    }
  }
  BagReader reader(path);
  reader.selectTopics({"/imu", "/imu_step"});
  const std::vector<SensorMessage> all = readAll(reader);
  EXPECT_EQ(reader.stats().stamped_ahead, 2u);
  EXPECT_EQ(reader.stats().skipped_bad, 2u);
  EXPECT_EQ(all.size(), 198u);
  for (const SensorMessage& m : all) EXPECT_LT(m.stamp(), m.topic == "/imu" ? 31.0 : 34.0);
  std::remove(path.c_str());
}

TEST(BagReader, SkipsAndCountsUnusableMessagesOrThrowsWhenStrict) {
  const std::string path = tempPath("bad_messages.bag");
  {
    rosbag::Bag bag(path, rosbag::bagmode::Write);
    sensor_msgs::PointCloud2 no_xyz = encodeCloud(makeScan(30.0, 5), CloudLayout::XYZI, "l");
    no_xyz.fields.erase(no_xyz.fields.begin());
    bag.write("/points", toRosTime(30.0), no_xyz);
    bag.write("/points", toRosTime(30.1),
              encodeCloud(makeScan(30.1, 5), CloudLayout::XYZI, "l"));
    sensor_msgs::Imu nan_imu = rosImu(30.05);
    nan_imu.angular_velocity.x = std::nan("");
    bag.write("/imu", toRosTime(30.05), nan_imu);
    sensor_msgs::Imu unstamped = rosImu(0.0);
    bag.write("/imu", toRosTime(30.2), unstamped);
  }
  {
    BagReader reader(path);
    reader.selectTopics({"points", "imu"});
    const std::vector<SensorMessage> all = readAll(reader);
    ASSERT_EQ(all.size(), 2u);
    EXPECT_NEAR(all[1].stamp(), 30.2, 1e-9);  // zero stamp replaced by the record time
    EXPECT_EQ(reader.stats().skipped_bad, 2u);
    EXPECT_EQ(reader.stats().zero_stamps, 1u);
  }
  ReaderOptions strict;
  strict.skip_bad_messages = false;
  BagReader reader(path, strict);
  reader.selectTopics({"points", "imu"});
  expectThrowsWith([&] { readAll(reader); }, "no 'x' field");
  std::remove(path.c_str());
}

}  // namespace
}  // namespace liosam::io
