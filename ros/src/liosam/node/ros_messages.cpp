#include "liosam/node/ros_messages.hpp"

#include "liosam/io/pointcloud2_encoder.hpp"
#include "liosam/io/ros_time.hpp"

namespace liosam::node {

geometry_msgs::Pose toPoseMsg(const Pose& T) {
  geometry_msgs::Pose msg;
  msg.position.x = T.translation().x();
  msg.position.y = T.translation().y();
  msg.position.z = T.translation().z();
  const Quat q(T.linear());
  msg.orientation.x = q.x();
  msg.orientation.y = q.y();
  msg.orientation.z = q.z();
  msg.orientation.w = q.w();
  return msg;
}

geometry_msgs::TransformStamped toTransformMsg(const Pose& T_parent_child, double t,
                                               const std::string& parent, const std::string& child) {
  geometry_msgs::TransformStamped msg;
  msg.header.stamp = io::toRosTime(t);
  msg.header.frame_id = parent;
  msg.child_frame_id = child;
  const geometry_msgs::Pose pose = toPoseMsg(T_parent_child);
  msg.transform.translation.x = pose.position.x;
  msg.transform.translation.y = pose.position.y;
  msg.transform.translation.z = pose.position.z;
  msg.transform.rotation = pose.orientation;
  return msg;
}

nav_msgs::Odometry toOdometryMsg(const Pose& T_parent_child, const Vec3& v_world,
                                 const Vec3& w_child, double t, const std::string& parent,
                                 const std::string& child) {
  nav_msgs::Odometry msg;
  msg.header.stamp = io::toRosTime(t);
  msg.header.frame_id = parent;
  msg.child_frame_id = child;
  msg.pose.pose = toPoseMsg(T_parent_child);
  const Vec3 v_child = T_parent_child.linear().transpose() * v_world;
  msg.twist.twist.linear.x = v_child.x();
  msg.twist.twist.linear.y = v_child.y();
  msg.twist.twist.linear.z = v_child.z();
  msg.twist.twist.angular.x = w_child.x();
  msg.twist.twist.angular.y = w_child.y();
  msg.twist.twist.angular.z = w_child.z();
  return msg;
}

nav_msgs::Path toPathMsg(const KeyframeSnapshot& keyframes, double t, const std::string& frame) {
  nav_msgs::Path path;
  path.header.stamp = io::toRosTime(t);
  path.header.frame_id = frame;
  path.poses.reserve(keyframes.size());
  for (const auto& kf : keyframes) {
    geometry_msgs::PoseStamped pose;
    pose.header.stamp = io::toRosTime(kf.t);
    pose.header.frame_id = frame;
    pose.pose = toPoseMsg(kf.T_world_imu);
    path.poses.push_back(pose);
  }
  return path;
}

sensor_msgs::PointCloud2 toCloudMsg(const registration::PointCloud& points, double t,
                                    const std::string& frame) {
  LidarScan scan;
  scan.stamp = t;
  scan.frame_id = frame;
  scan.points.reserve(points.size());
  for (const auto& p : points) {
    LidarPoint q;
    q.x = p.x();
    q.y = p.y();
    q.z = p.z();
    scan.points.push_back(q);
  }
  return io::encodeCloud(scan, io::CloudLayout::XYZI, frame);
}

}  // namespace liosam::node
