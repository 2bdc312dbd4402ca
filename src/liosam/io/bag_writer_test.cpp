// BagWriter checked against rosbag's own reader (independent of BagReader).
#include "liosam/io/bag_writer.hpp"

#include <cstdio>
#include <unistd.h>
#include <string>

#include <gtest/gtest.h>
#include <nav_msgs/Odometry.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/NavSatFix.h>
#include <sensor_msgs/PointCloud2.h>

namespace liosam::io {
namespace {

std::string tempBag(const std::string& name) {
  return ::testing::TempDir() + "liosam_io_" + std::to_string(::getpid()) + "_" + name + ".bag";
}

TEST(BagWriter, WritesMessagesWithRecordTimeEqualToHeaderStamp) {
  const std::string path = tempBag("writer_basic");
  {
    BagWriter writer(path);
    ImuSample imu;
    imu.t = 100.25;
    imu.gyro = Vec3(0.1, -0.2, 0.3);
    imu.acc = Vec3(0.5, 0.0, 9.81);
    writer.writeImu("/imu_raw", imu);
    imu.t = 100.5;
    imu.orientation = Quat(Eigen::AngleAxisd(0.3, Vec3::UnitZ()));
    writer.writeImu("/imu_raw", imu, "imu9");
    GpsFix nav;
    nav.t = 101.0;
    nav.status = GpsFix::Status::SbasFix;
    nav.value = Vec3(48.1, 11.5, 520.0);
    nav.covariance = Vec3(1.0, 2.0, 3.0).asDiagonal();
    writer.writeNavSatFix("/gps/fix", nav);
    GpsFix local = nav;
    local.t = 101.5;
    local.kind = GpsFix::Kind::Local;
    local.value = Vec3(3.0, -4.0, 0.5);
    writer.writeGpsOdometry("odometry/gps", local);
    LidarScan scan;
    scan.stamp = 100.75;
    scan.has_ring = scan.has_time = true;
    scan.points.push_back({1.f, 2.f, 3.f, 7.f, 0.05f, 3});
    writer.writeCloud("/points_raw", scan, CloudLayout::Velodyne);
    writer.close();
  }
  rosbag::Bag bag(path, rosbag::bagmode::Read);
  rosbag::View view(bag);
  std::vector<std::string> topics;
  for (const rosbag::MessageInstance& m : view) {
    topics.push_back(m.getTopic());
    if (auto imu = m.instantiate<sensor_msgs::Imu>()) {
      EXPECT_EQ(m.getTime(), imu->header.stamp);
      if (imu->header.frame_id == "imu_link") {
        EXPECT_EQ(imu->orientation_covariance[0], -1.0);
        EXPECT_EQ(imu->orientation.w, 0.0);
      } else {
        EXPECT_EQ(imu->header.frame_id, "imu9");
        EXPECT_GT(imu->orientation_covariance[0], 0.0);
        EXPECT_NEAR(imu->orientation.z, std::sin(0.15), 1e-12);
      }
      EXPECT_DOUBLE_EQ(imu->angular_velocity.y, -0.2);
      EXPECT_DOUBLE_EQ(imu->linear_acceleration.z, 9.81);
      EXPECT_GT(imu->angular_velocity_covariance[0], 0.0);
    } else if (auto fix = m.instantiate<sensor_msgs::NavSatFix>()) {
      EXPECT_EQ(m.getTime(), fix->header.stamp);
      EXPECT_EQ(fix->status.status, 1);
      EXPECT_DOUBLE_EQ(fix->latitude, 48.1);
      EXPECT_DOUBLE_EQ(fix->position_covariance[4], 2.0);
    } else if (auto odom = m.instantiate<nav_msgs::Odometry>()) {
      EXPECT_DOUBLE_EQ(odom->pose.pose.position.y, -4.0);
      EXPECT_DOUBLE_EQ(odom->pose.covariance[14], 3.0);
    } else if (auto cloud = m.instantiate<sensor_msgs::PointCloud2>()) {
      EXPECT_EQ(m.getTime(), cloud->header.stamp);
      EXPECT_EQ(cloud->header.frame_id, "lidar");
      EXPECT_EQ(cloud->width, 1u);
      EXPECT_EQ(cloud->point_step, 22u);
    } else {
      ADD_FAILURE() << "unexpected type " << m.getDataType();
    }
  }
  EXPECT_EQ(topics, (std::vector<std::string>{"/imu_raw", "/imu_raw", "/points_raw", "/gps/fix",
                                              "odometry/gps"}));
  std::remove(path.c_str());
}

TEST(BagWriter, RejectsBadPathsKindsAndStamps) {
  EXPECT_THROW(BagWriter("/nonexistent_dir_liosam/x.bag"), BagError);
  const std::string path = tempBag("writer_bad");
  BagWriter writer(path);
  GpsFix fix;
  fix.kind = GpsFix::Kind::Local;
  EXPECT_THROW(writer.writeNavSatFix("/fix", fix), BagError);
  fix.kind = GpsFix::Kind::Geodetic;
  EXPECT_THROW(writer.writeGpsOdometry("/odom", fix), BagError);
  ImuSample imu;
  imu.t = -1.0;
  EXPECT_THROW(writer.writeImu("/imu", imu), BagError);
  LidarScan no_time;
  no_time.stamp = 1.0;
  EXPECT_THROW(writer.writeCloud("/points", no_time, CloudLayout::Ouster), BagError);
  writer.close();
  imu.t = 1.0;
  EXPECT_THROW(writer.writeImu("/imu", imu), BagError);
  std::remove(path.c_str());
}

}  // namespace
}  // namespace liosam::io
