#include "liosam/node/online_estimator.hpp"

#include <algorithm>
#include <deque>
#include <filesystem>

#include <gtest/gtest.h>

#include "liosam/io/bag_reader.hpp"
#include "liosam/sim/recording.hpp"

namespace liosam::node {
namespace {
namespace fs = std::filesystem;

/// A short simulated campus recording, read back in header-stamp order as `liosam run` reads
/// it, with the params.yaml the simulator wrote for it.
struct Recording {
  Config config;
  std::vector<io::SensorMessage> messages;
  std::size_t scans = 0;
};

const Recording& recording() {
  static const Recording rec = [] {
    sim::ScenarioOptions options;
    options.name = "campus";
    options.duration = 5.0;
    const fs::path dir = fs::temp_directory_path() / ("liosam_online_estimator_" + std::to_string(::getpid()));
    const sim::RecordingSummary summary = sim::simulateToDirectory(sim::makeScenario(options), dir.string());
    Recording r;
    r.config = loadConfig((dir / "params.yaml").string());
    io::BagReader reader(summary.bag_path);
    reader.selectTopics({r.config.topics.point_cloud, r.config.topics.imu});
    while (auto m = reader.next()) {
      if (std::holds_alternative<LidarScan>(m->data)) ++r.scans;
      r.messages.push_back(std::move(*m));
    }
    fs::remove_all(dir);
    return r;
  }();
  return rec;
}

void push(InputQueue& queue, const io::SensorMessage& m) {
  if (const auto* imu = std::get_if<ImuSample>(&m.data)) {
    queue.pushImu(*imu);
  } else if (const auto* scan = std::get_if<LidarScan>(&m.data)) {
    queue.pushScan({*scan, Clock::now()});
  }
}

/// The bag's messages in the order a driver publishes them: each sweep `delay` seconds after
/// its stamp, i.e. after the IMU samples stamped up to stamp + delay.
std::vector<io::SensorMessage> publishedLate(const std::vector<io::SensorMessage>& messages, double delay) {
  std::vector<io::SensorMessage> out;
  std::deque<const io::SensorMessage*> sweeps;
  for (const auto& m : messages) {
    if (std::holds_alternative<LidarScan>(m.data)) {
      sweeps.push_back(&m);
      continue;
    }
    while (!sweeps.empty() && sweeps.front()->stamp() + delay < m.stamp()) {
      out.push_back(*sweeps.front());
      sweeps.pop_front();
    }
    out.push_back(m);
  }
  for (const auto* m : sweeps) out.push_back(*m);
  return out;
}

std::vector<StampedPose> collect(const Config& config, InputQueue& queue,
                                 const std::vector<io::SensorMessage>& messages, bool push_first) {
  std::vector<StampedPose> poses;
  auto handler = [&](const ProcessedScan& s) {
    poses.push_back({s.result.stamp, s.result.T_world_imu_at_stamp});
    EXPECT_GE(s.latency, 0.0);
    EXPECT_GE(s.system.counters().scans, poses.size());
  };
  if (push_first)
    for (const auto& m : messages) push(queue, m);
  OnlineEstimator estimator(config, queue, handler);
  if (!push_first)
    for (const auto& m : messages) push(queue, m);
  estimator.finish();
  EXPECT_FALSE(estimator.failed());
  return poses;
}

std::vector<StampedPose> offlineTrajectory(const Recording& rec) {
  // The offline way (pipeline/offline_run.cpp): add, process after every message, flush.
  pipeline::LioSamSystem offline(rec.config);
  std::vector<StampedPose> expected;
  auto keep = [&](const std::vector<odometry::ScanResult>& results) {
    for (const auto& r : results) expected.push_back({r.stamp, r.T_world_imu_at_stamp});
  };
  for (const auto& m : rec.messages) {
    if (const auto* imu = std::get_if<ImuSample>(&m.data)) offline.addImu(*imu);
    if (const auto* scan = std::get_if<LidarScan>(&m.data)) offline.addScan(*scan);
    keep(offline.process());
  }
  keep(offline.process(true));
  return expected;
}

void expectIdentical(const std::vector<StampedPose>& online, const std::vector<StampedPose>& expected) {
  ASSERT_EQ(online.size(), expected.size());
  for (std::size_t i = 0; i < online.size(); ++i) {
    EXPECT_EQ(online[i].t, expected[i].t);
    EXPECT_EQ(online[i].pose.matrix(), expected[i].pose.matrix()) << "scan " << i;
  }
}

TEST(OnlineEstimator, WithoutDropsGivesTheOfflineTrajectoryBitForBit) {
  const Recording& rec = recording();
  ASSERT_GT(rec.scans, 40u);
  const std::vector<StampedPose> expected = offlineTrajectory(rec);
  ASSERT_GT(expected.size(), 30u);
  InputQueue queue(rec.scans);  // room for every scan: nothing is dropped
  expectIdentical(collect(rec.config, queue, rec.messages, false), expected);
  EXPECT_EQ(queue.stats().scans_dropped, 0u);
}

TEST(OnlineEstimator, SweepsPublishedAtTheirEndStillGiveTheOfflineTrajectory) {
  // A driver publishes a sweep after the IMU samples of its whole period and beyond; the
  // estimator must still see the bag's header-stamp order.
  const Recording& rec = recording();
  InputQueue queue(rec.scans);
  expectIdentical(collect(rec.config, queue, publishedLate(rec.messages, 0.13), false),
                  offlineTrajectory(rec));
}

TEST(OnlineEstimator, AScanNotAfterThePreviousOneIsSkippedAndCounted) {
  const Recording& rec = recording();
  std::vector<io::SensorMessage> messages = rec.messages;
  const auto tenth = std::find_if(messages.begin() + static_cast<std::ptrdiff_t>(messages.size() / 2),
                                  messages.end(), [](const io::SensorMessage& m) {
                                    return std::holds_alternative<LidarScan>(m.data);
                                  });
  ASSERT_NE(tenth, messages.end());
  messages.push_back(*tenth);  // a publisher restarted: an old sweep again
  InputQueue queue(rec.scans + 1);
  std::vector<StampedPose> poses;
  OnlineEstimator estimator(rec.config, queue, [&](const ProcessedScan& s) {
    poses.push_back({s.result.stamp, s.result.T_world_imu_at_stamp});
  });
  for (const auto& m : messages) push(queue, m);
  estimator.finish();
  EXPECT_EQ(estimator.scansOutOfOrder(), 1u);
  expectIdentical(poses, offlineTrajectory(rec));
}

TEST(OnlineEstimator, AnOverloadedQueueDropsOldScansButNoImu) {
  const Recording& rec = recording();
  InputQueue queue(3);
  // Everything arrives before the thread starts: only the 3 newest scans survive.
  const std::vector<StampedPose> poses = collect(rec.config, queue, rec.messages, true);
  const InputQueueStats stats = queue.stats();
  EXPECT_EQ(stats.scans_in, rec.scans);
  EXPECT_EQ(stats.scans_dropped, rec.scans - 3);
  EXPECT_EQ(stats.imu_in, rec.messages.size() - rec.scans);
  std::vector<double> last_stamps;
  for (const auto& m : rec.messages)
    if (std::holds_alternative<LidarScan>(m.data)) last_stamps.push_back(m.stamp());
  last_stamps.erase(last_stamps.begin(), last_stamps.end() - 3);
  // The first surviving scan initializes the estimator (the IMU before it is all there), the
  // other two are tracked from it.
  ASSERT_EQ(poses.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(poses[i].t, last_stamps[i]);
  EXPECT_TRUE(poses.back().pose.matrix().allFinite());
}

}  // namespace
}  // namespace liosam::node
