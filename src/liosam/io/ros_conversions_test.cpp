#include "liosam/io/ros_conversions.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace liosam::io {
namespace {

TEST(RosConversions, ImuOrientationOnlyWhenValid) {
  sensor_msgs::Imu msg;
  msg.header.stamp = ros::Time(3, 500000000);
  msg.orientation.w = 2.0;  // |q| = 2: not a rotation
  EXPECT_FALSE(toImuSample(msg)->orientation);
  msg.orientation.w = 0.0;
  msg.orientation.z = 1.02;  // slightly unnormalized: accepted and normalized
  const auto s = toImuSample(msg);
  ASSERT_TRUE(s->orientation);
  EXPECT_NEAR(s->orientation->norm(), 1.0, 1e-15);
  EXPECT_DOUBLE_EQ(s->t, 3.5);
  msg.orientation_covariance[0] = -1.0;
  EXPECT_FALSE(toImuSample(msg)->orientation);
  msg.linear_acceleration.y = INFINITY;
  EXPECT_FALSE(toImuSample(msg));
}

TEST(RosConversions, NavSatFixStatusAndCovarianceTypes) {
  sensor_msgs::NavSatFix msg;
  msg.latitude = 1.0;
  msg.longitude = 2.0;
  msg.altitude = 3.0;
  msg.status.status = 7;  // not a ROS status value
  for (int i = 0; i < 9; ++i) msg.position_covariance[i] = 0.1 * (i + 1);
  msg.position_covariance_type = sensor_msgs::NavSatFix::COVARIANCE_TYPE_KNOWN;
  GpsFix fix = *toGpsFix(msg, 4.0);
  EXPECT_EQ(fix.status, GpsFix::Status::NoFix);
  EXPECT_EQ(fix.kind, GpsFix::Kind::Geodetic);
  EXPECT_DOUBLE_EQ(fix.covariance(0, 1), 0.2);
  EXPECT_DOUBLE_EQ(fix.covariance(2, 1), 0.8);

  msg.status.status = sensor_msgs::NavSatStatus::STATUS_SBAS_FIX;
  msg.position_covariance_type = sensor_msgs::NavSatFix::COVARIANCE_TYPE_DIAGONAL_KNOWN;
  fix = *toGpsFix(msg, 4.0);
  EXPECT_EQ(fix.status, GpsFix::Status::SbasFix);
  EXPECT_EQ(fix.covariance, Mat3(Vec3(0.1, 0.5, 0.9).asDiagonal()));

  msg.position_covariance_type = sensor_msgs::NavSatFix::COVARIANCE_TYPE_UNKNOWN;
  EXPECT_EQ(toGpsFix(msg, 4.0)->covariance, Mat3(Vec3::Constant(4.0).asDiagonal()));

  msg.position_covariance_type = sensor_msgs::NavSatFix::COVARIANCE_TYPE_KNOWN;
  msg.position_covariance[4] = 0.0;  // a zero variance would make a singular factor
  EXPECT_EQ(toGpsFix(msg, 9.0)->covariance, Mat3(Vec3::Constant(9.0).asDiagonal()));

  msg.latitude = NAN;  // receivers without a fix often send NaN
  EXPECT_FALSE(toGpsFix(msg, 4.0));
}

TEST(RosConversions, OdometryGpsIsLocalWithXyzCovarianceBlock) {
  nav_msgs::Odometry msg;
  msg.header.stamp = ros::Time(7, 0);
  msg.pose.pose.position.x = 1.5;
  msg.pose.pose.position.z = -2.0;
  for (int i = 0; i < 36; ++i) msg.pose.covariance[i] = 1.0 + i;
  const GpsFix fix = *toGpsFix(msg, 4.0);
  EXPECT_EQ(fix.kind, GpsFix::Kind::Local);
  EXPECT_EQ(fix.status, GpsFix::Status::Fix);
  EXPECT_EQ(fix.value, Vec3(1.5, 0.0, -2.0));
  EXPECT_DOUBLE_EQ(fix.covariance(1, 2), 1.0 + 6 + 2);
  EXPECT_DOUBLE_EQ(fix.covariance(2, 2), 1.0 + 14);
  EXPECT_DOUBLE_EQ(fix.t, 7.0);
}

}  // namespace
}  // namespace liosam::io
