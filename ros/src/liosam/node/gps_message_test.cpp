#include "liosam/node/gps_message.hpp"

#include <stdexcept>

#include <gtest/gtest.h>
#include <nav_msgs/Odometry.h>
#include <sensor_msgs/NavSatFix.h>

#include "liosam/io/ros_conversions.hpp"

namespace liosam::node {
namespace {

/// `msg` as a publisher puts it on the wire, received through AnyMessage's own Serializer.
template <typename Msg>
AnyMessage received(const Msg& msg) {
  const ros::SerializedMessage wire = ros::serialization::serializeMessage(msg);
  AnyMessage any;
  // serializeMessage prefixes the 4-byte length; a subscriber sees the message after it.
  ros::serialization::IStream stream(wire.message_start, static_cast<uint32_t>(wire.num_bytes - 4));
  ros::serialization::deserialize(stream, any);
  return any;
}

sensor_msgs::NavSatFix navSatFix() {
  sensor_msgs::NavSatFix m;
  m.header.stamp = ros::Time(1700000012, 500000000);
  m.status.status = sensor_msgs::NavSatStatus::STATUS_FIX;
  m.latitude = 42.3601;
  m.longitude = -71.0942;
  m.altitude = 12.5;
  m.position_covariance = {1.0, 0, 0, 0, 1.5, 0, 0, 0, 9.0};
  m.position_covariance_type = sensor_msgs::NavSatFix::COVARIANCE_TYPE_DIAGONAL_KNOWN;
  return m;
}

void expectSame(const GpsFix& a, const GpsFix& b) {
  EXPECT_EQ(a.t, b.t);
  EXPECT_EQ(a.kind, b.kind);
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.value, b.value);
  EXPECT_EQ(a.covariance, b.covariance);
}

TEST(GpsMessage, AnyMessageIsAcceptedForEveryType) {
  EXPECT_STREQ(ros::message_traits::md5sum<AnyMessage>(), "*");
  EXPECT_STREQ(ros::message_traits::datatype<AnyMessage>(), "*");
}

TEST(GpsMessage, NavSatFixDecodesAsTheBagReaderDecodesIt) {
  const sensor_msgs::NavSatFix msg = navSatFix();
  const auto fix = decodeGps(received(msg), "sensor_msgs/NavSatFix", 4.0);
  ASSERT_TRUE(fix);
  EXPECT_EQ(fix->kind, GpsFix::Kind::Geodetic);
  expectSame(*fix, *io::toGpsFix(msg, 4.0));
}

TEST(GpsMessage, OdometryDecodesAsALocalFix) {
  nav_msgs::Odometry msg;
  msg.header.stamp = ros::Time(1700000003, 0);
  msg.pose.pose.position.x = 3.0;
  msg.pose.pose.position.y = -4.0;
  msg.pose.pose.position.z = 0.5;
  msg.pose.pose.orientation.w = 1.0;
  msg.pose.covariance[0] = msg.pose.covariance[7] = 2.0;
  msg.pose.covariance[14] = 8.0;
  const auto fix = decodeGps(received(msg), "nav_msgs/Odometry", 4.0);
  ASSERT_TRUE(fix);
  EXPECT_EQ(fix->kind, GpsFix::Kind::Local);
  EXPECT_EQ(fix->value, Vec3(3.0, -4.0, 0.5));
  expectSame(*fix, *io::toGpsFix(msg, 4.0));
}

TEST(GpsMessage, NonFiniteFixIsNullopt) {
  sensor_msgs::NavSatFix msg = navSatFix();
  msg.latitude = std::nan("");
  EXPECT_FALSE(decodeGps(received(msg), "sensor_msgs/NavSatFix", 4.0));
}

TEST(GpsMessage, OtherTypesAndShortMessagesThrow) {
  const AnyMessage fix = received(navSatFix());
  EXPECT_THROW(decodeGps(fix, "geometry_msgs/PointStamped", 4.0), std::invalid_argument);
  AnyMessage cut = fix;
  cut.bytes.resize(20);
  EXPECT_ANY_THROW(decodeGps(cut, "sensor_msgs/NavSatFix", 4.0));
}

}  // namespace
}  // namespace liosam::node
