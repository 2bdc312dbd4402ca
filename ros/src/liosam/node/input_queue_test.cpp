#include "liosam/node/input_queue.hpp"

#include <thread>

#include <gtest/gtest.h>

namespace liosam::node {
namespace {

ImuSample imuAt(double t) {
  ImuSample s;
  s.t = t;
  return s;
}

QueuedScan scanAt(double t) {
  QueuedScan q;
  q.scan.stamp = t;
  q.received = Clock::now();
  return q;
}

double stampOf(const QueueItem& item) {
  if (const auto* imu = std::get_if<ImuSample>(&item)) return imu->t;
  if (const auto* fix = std::get_if<GpsFix>(&item)) return fix->t;
  return std::get<QueuedScan>(item).scan.stamp;
}

GpsFix fixAt(double t) {
  GpsFix f;
  f.t = t;
  return f;
}

TEST(InputQueue, DeliversInArrivalOrderAcrossKinds) {
  InputQueue queue(4);
  queue.pushImu(imuAt(0.0));
  queue.pushScan(scanAt(0.05));
  queue.pushImu(imuAt(0.01));  // arrival order, not stamp order
  queue.close();
  std::vector<double> stamps;
  while (auto item = queue.pop()) stamps.push_back(stampOf(*item));
  EXPECT_EQ(stamps, (std::vector<double>{0.0, 0.05, 0.01}));
}

TEST(InputQueue, DropsOldestWaitingScanNeverImuOrGps) {
  InputQueue queue(2);
  for (int k = 0; k < 5; ++k) {
    queue.pushImu(imuAt(k * 0.1));
    queue.pushGps(fixAt(k * 0.1));
    const auto dropped = queue.pushScan(scanAt(k * 0.1 + 0.05));
    if (k < 2) {
      EXPECT_FALSE(dropped);
    } else {
      ASSERT_TRUE(dropped);
      EXPECT_DOUBLE_EQ(*dropped, (k - 2) * 0.1 + 0.05);  // the oldest one still waiting
    }
  }
  queue.close();
  std::vector<double> imu, gps, scans;
  while (auto item = queue.pop()) {
    if (std::holds_alternative<ImuSample>(*item)) imu.push_back(stampOf(*item));
    if (std::holds_alternative<GpsFix>(*item)) gps.push_back(stampOf(*item));
    if (std::holds_alternative<QueuedScan>(*item)) scans.push_back(stampOf(*item));
  }
  EXPECT_EQ(imu.size(), 5u);
  EXPECT_EQ(gps.size(), 5u);
  EXPECT_EQ(scans, (std::vector<double>{3 * 0.1 + 0.05, 4 * 0.1 + 0.05}));  // the two newest
  const InputQueueStats stats = queue.stats();
  EXPECT_EQ(stats.imu_in, 5u);
  EXPECT_EQ(stats.gps_in, 5u);
  EXPECT_EQ(stats.scans_in, 5u);
  EXPECT_EQ(stats.scans_dropped, 3u);
  EXPECT_EQ(stats.max_scans_waiting, 2u);
  EXPECT_EQ(stats.max_measurements_waiting, 10u);
}

TEST(InputQueue, PoppedScansFreeTheirSlot) {
  InputQueue queue(1);
  EXPECT_FALSE(queue.pushScan(scanAt(1.0)));
  ASSERT_TRUE(queue.pop());
  EXPECT_FALSE(queue.pushScan(scanAt(2.0)));  // the first one is no longer waiting
  EXPECT_EQ(queue.stats().scans_dropped, 0u);
}

TEST(InputQueue, CloseDeliversTheRestThenEnds) {
  InputQueue queue(1);
  queue.pushImu(imuAt(1.0));
  queue.close();
  queue.pushImu(imuAt(2.0));  // ignored after close
  queue.pushScan(scanAt(2.0));
  auto first = queue.pop();
  ASSERT_TRUE(first);
  EXPECT_DOUBLE_EQ(stampOf(*first), 1.0);
  EXPECT_FALSE(queue.pop());
  EXPECT_EQ(queue.stats().imu_in, 1u);
}

TEST(InputQueue, PopWaitsForAProducer) {
  InputQueue queue(1);
  std::thread producer([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    queue.pushImu(imuAt(3.0));
  });
  auto item = queue.pop();
  producer.join();
  ASSERT_TRUE(item);
  EXPECT_DOUBLE_EQ(stampOf(*item), 3.0);
}

TEST(InputQueue, RejectsZeroCapacity) { EXPECT_THROW(InputQueue(0), std::invalid_argument); }

}  // namespace
}  // namespace liosam::node
