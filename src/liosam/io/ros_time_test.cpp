#include "liosam/io/ros_time.hpp"

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

namespace liosam::io {
namespace {

TEST(RosTime, RoundsToNanosecondsAndCarries) {
  EXPECT_EQ(toRosTime(100.005), ros::Time(100, 5000000));
  EXPECT_EQ(toRosTime(7.9999999999), ros::Time(8, 0));  // rounding carries into the second
  EXPECT_EQ(toRosTime(0.0), ros::Time(0, 0));
  const double epoch = 1700000000.123456789;
  EXPECT_NEAR(toSeconds(toRosTime(epoch)), epoch, 1e-6);
}

TEST(RosTime, RejectsWhatAStampCannotHold) {
  EXPECT_THROW(toRosTime(-0.5), std::out_of_range);
  EXPECT_THROW(toRosTime(NAN), std::out_of_range);
  EXPECT_THROW(toRosTime(INFINITY), std::out_of_range);
  EXPECT_THROW(toRosTime(5e9), std::out_of_range);
}

}  // namespace
}  // namespace liosam::io
