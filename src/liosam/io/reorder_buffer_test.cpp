#include "liosam/io/reorder_buffer.hpp"

#include <gtest/gtest.h>

namespace liosam::io {
namespace {

SensorMessage imuAt(double t, const std::string& topic = "imu") {
  ImuSample s;
  s.t = t;
  return {topic, s};
}

SensorMessage cloudAt(double t, std::size_t points) {
  LidarScan scan;
  scan.stamp = t;
  scan.points.resize(points);
  return {"points", scan};
}

TEST(ReorderBuffer, HoldsMessagesForTheWindowThenReleasesOldestFirst) {
  ReorderBuffer buffer(1.0, 1u << 30);
  buffer.push(imuAt(10.3));
  buffer.push(cloudAt(10.0, 10));
  buffer.push(imuAt(10.9));
  EXPECT_FALSE(buffer.popReady());  // newest 10.9: nothing is 1 s old yet
  buffer.push(imuAt(11.0));
  auto first = buffer.popReady();
  ASSERT_TRUE(first);
  EXPECT_EQ(first->topic, "points");
  EXPECT_FALSE(buffer.popReady());
  EXPECT_EQ(buffer.size(), 3u);
  EXPECT_DOUBLE_EQ(buffer.popOldest()->stamp(), 10.3);
  EXPECT_DOUBLE_EQ(buffer.popOldest()->stamp(), 10.9);
  EXPECT_DOUBLE_EQ(buffer.popOldest()->stamp(), 11.0);
  EXPECT_FALSE(buffer.popOldest());
  EXPECT_EQ(buffer.bytes(), 0u);
}

TEST(ReorderBuffer, EqualStampsLeaveInPushOrder) {
  ReorderBuffer buffer(1.0, 1u << 30);
  for (const char* topic : {"c", "a", "b", "a2"}) buffer.push(imuAt(5.0, topic));
  std::string order;
  while (auto m = buffer.popOldest()) order += m->topic + " ";
  EXPECT_EQ(order, "c a b a2 ");
}

TEST(ReorderBuffer, ReleasesEarlyWhenOverTheMemoryBudget) {
  const std::size_t cloud_bytes = approximateBytes(cloudAt(0.0, 10000));
  ReorderBuffer buffer(1.0, 3 * cloud_bytes);
  for (int i = 0; i < 3; ++i) buffer.push(cloudAt(0.1 * i, 10000));
  EXPECT_FALSE(buffer.popReady());
  buffer.push(cloudAt(0.3, 10000));  // 4 clouds > budget of 3
  auto early = buffer.popReady();
  ASSERT_TRUE(early);
  EXPECT_DOUBLE_EQ(early->stamp(), 0.0);
  EXPECT_FALSE(buffer.popReady());
  EXPECT_LE(buffer.bytes(), 3 * cloud_bytes);
}

}  // namespace
}  // namespace liosam::io
