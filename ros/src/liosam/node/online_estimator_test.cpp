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

/// A short simulated campus recording with GPS, read back in header-stamp order as `liosam
/// run` reads it, with the params.yaml the simulator wrote for it.
struct Recording {
  Config config;
  std::vector<io::SensorMessage> messages;
  std::size_t scans = 0, imu = 0, gps = 0;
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
    reader.selectTopics({r.config.topics.point_cloud, r.config.topics.imu, r.config.topics.gps});
    while (auto m = reader.next()) {
      if (std::holds_alternative<LidarScan>(m->data)) ++r.scans;
      if (std::holds_alternative<ImuSample>(m->data)) ++r.imu;
      if (std::holds_alternative<GpsFix>(m->data)) ++r.gps;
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
  } else {
    queue.pushGps(std::get<GpsFix>(m.data));
  }
}

/// What a run gives: the trajectory and, at its end, the graph's GPS counters.
struct Outcome {
  std::vector<StampedPose> poses;
  std::size_t gps_received = 0, gps_pending = 0;
};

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

Outcome collect(const Config& config, InputQueue& queue, const std::vector<io::SensorMessage>& messages,
                bool push_first, std::size_t* late_gps = nullptr) {
  Outcome out;
  auto handler = [&](const ProcessedScan& s) {
    out.poses.push_back({s.result.stamp, s.result.T_world_imu_at_stamp});
    EXPECT_GE(s.latency, 0.0);
    EXPECT_GE(s.system.counters().scans, out.poses.size());
  };
  if (push_first)
    for (const auto& m : messages) push(queue, m);
  OnlineEstimator estimator(config, queue, handler);
  if (!push_first)
    for (const auto& m : messages) push(queue, m);
  estimator.finish();
  EXPECT_FALSE(estimator.failed());
  const graph::GraphCounters g = estimator.graphCounters();
  out.gps_received = g.gps.received;
  out.gps_pending = g.gps_pending;
  if (late_gps != nullptr) *late_gps = estimator.lateGps();
  return out;
}

Outcome offlineRun(const Recording& rec) {
  // The offline way (pipeline/offline_run.cpp): add, process after every message, flush.
  pipeline::LioSamSystem offline(rec.config);
  Outcome out;
  auto keep = [&](const std::vector<odometry::ScanResult>& results) {
    for (const auto& r : results) out.poses.push_back({r.stamp, r.T_world_imu_at_stamp});
  };
  for (const auto& m : rec.messages) {
    if (const auto* imu = std::get_if<ImuSample>(&m.data)) offline.addImu(*imu);
    if (const auto* scan = std::get_if<LidarScan>(&m.data)) offline.addScan(*scan);
    if (const auto* fix = std::get_if<GpsFix>(&m.data)) offline.addGps(*fix);
    keep(offline.process());
  }
  keep(offline.process(true));
  out.gps_received = offline.graphCounters().gps.received;
  out.gps_pending = offline.graphCounters().gps_pending;
  return out;
}

void expectIdentical(const Outcome& online, const Outcome& expected) {
  ASSERT_EQ(online.poses.size(), expected.poses.size());
  for (std::size_t i = 0; i < online.poses.size(); ++i) {
    EXPECT_EQ(online.poses[i].t, expected.poses[i].t);
    EXPECT_EQ(online.poses[i].pose.matrix(), expected.poses[i].pose.matrix()) << "scan " << i;
  }
  EXPECT_EQ(online.gps_received, expected.gps_received);
  EXPECT_EQ(online.gps_pending, expected.gps_pending);
}

/// The GPS fixes `delay` seconds after their stamp (a slow GNSS pipeline), the rest in order;
/// `behind` counts the fixes that come after a later-stamped IMU sample or scan.
std::vector<io::SensorMessage> fixesLate(const std::vector<io::SensorMessage>& messages, double delay,
                                         std::size_t& behind) {
  std::vector<io::SensorMessage> out;
  std::deque<const io::SensorMessage*> fixes;
  for (const auto& m : messages) {
    if (std::holds_alternative<GpsFix>(m.data)) {
      fixes.push_back(&m);
      continue;
    }
    while (!fixes.empty() && fixes.front()->stamp() + delay < m.stamp()) {
      out.push_back(*fixes.front());
      fixes.pop_front();
      ++behind;
    }
    out.push_back(m);
  }
  for (const auto* m : fixes) out.push_back(*m);
  return out;
}

TEST(OnlineEstimator, WithoutDropsGivesTheOfflineTrajectoryBitForBit) {
  const Recording& rec = recording();
  ASSERT_GT(rec.scans, 40u);
  ASSERT_GE(rec.gps, 9u);  // 2 Hz
  const Outcome expected = offlineRun(rec);
  ASSERT_GT(expected.poses.size(), 30u);
  ASSERT_EQ(expected.gps_received, rec.gps);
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
                  offlineRun(rec));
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
  Outcome online;
  OnlineEstimator estimator(rec.config, queue, [&](const ProcessedScan& s) {
    online.poses.push_back({s.result.stamp, s.result.T_world_imu_at_stamp});
  });
  for (const auto& m : messages) push(queue, m);
  estimator.finish();
  EXPECT_EQ(estimator.scansOutOfOrder(), 1u);
  const graph::GraphCounters g = estimator.graphCounters();
  online.gps_received = g.gps.received;
  online.gps_pending = g.gps_pending;
  expectIdentical(online, offlineRun(rec));
}

TEST(OnlineEstimator, AFixDeliveredAfterTheNextImuSampleStillGivesTheOfflineResult) {
  // rosbag play publishes each fix and the IMU sample after it microseconds apart on two
  // connections: the node may get the sample first. The gate's GPS window restores the order.
  const Recording& rec = recording();
  std::vector<io::SensorMessage> swapped = rec.messages;
  std::size_t swaps = 0;
  for (std::size_t i = 0; i + 1 < swapped.size(); ++i) {
    if (std::holds_alternative<GpsFix>(swapped[i].data) && std::holds_alternative<ImuSample>(swapped[i + 1].data)) {
      std::swap(swapped[i], swapped[i + 1]);
      ++i;
      ++swaps;
    }
  }
  ASSERT_GT(swaps, 5u);
  InputQueue queue(rec.scans);
  std::size_t late = 0;
  expectIdentical(collect(rec.config, queue, swapped, false, &late), offlineRun(rec));
  EXPECT_EQ(late, 0u);
}

TEST(OnlineEstimator, FixesArrivingLateAreFedOnArrivalAndCounted) {
  // A GNSS pipeline 0.3 s behind: the fixes miss their place among the IMU samples (the
  // lead is half a scan period), so the order cannot be the offline one; none may be lost.
  const Recording& rec = recording();
  InputQueue queue(rec.scans);
  std::size_t late = 0, behind = 0;
  const Outcome online = collect(rec.config, queue, fixesLate(rec.messages, 0.3, behind), false, &late);
  EXPECT_GE(behind, rec.gps - 1);  // all but those within 0.3 s of the end
  EXPECT_EQ(late, behind);
  EXPECT_EQ(online.gps_received, rec.gps);
  EXPECT_EQ(online.poses.size(), offlineRun(rec).poses.size());
}

TEST(OnlineEstimator, AnOverloadedQueueDropsOldScansButNoImuOrGps) {
  const Recording& rec = recording();
  InputQueue queue(3);
  // Everything arrives before the thread starts: only the 3 newest scans survive.
  const std::vector<StampedPose> poses = collect(rec.config, queue, rec.messages, true).poses;
  const InputQueueStats stats = queue.stats();
  EXPECT_EQ(stats.scans_in, rec.scans);
  EXPECT_EQ(stats.scans_dropped, rec.scans - 3);
  EXPECT_EQ(stats.imu_in, rec.imu);
  EXPECT_EQ(stats.gps_in, rec.gps);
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
