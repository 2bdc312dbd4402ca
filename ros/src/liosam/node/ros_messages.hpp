#pragma once
// Our poses, states and clouds as the ROS messages LIO-SAM publishes. Conventions:
//   a Pose T_parent_child becomes a message in frame `parent` with child `child`;
//   nav_msgs/Odometry twist is expressed in the child frame (REP 103/105, nav_msgs), i.e. the
//   world velocity rotated into the body frame; angular velocity is the body rate.
#include <string>

#include <geometry_msgs/Pose.h>
#include <geometry_msgs/TransformStamped.h>
#include <nav_msgs/Odometry.h>
#include <nav_msgs/Path.h>
#include <sensor_msgs/PointCloud2.h>

#include "liosam/node/keyframe_store.hpp"
#include "liosam/registration/point_cloud.hpp"

namespace liosam::node {

geometry_msgs::Pose toPoseMsg(const Pose& T);

geometry_msgs::TransformStamped toTransformMsg(const Pose& T_parent_child, double t,
                                               const std::string& parent, const std::string& child);

/// `v_world` is the child's velocity in the parent frame, `w_child` its body rate.
nav_msgs::Odometry toOdometryMsg(const Pose& T_parent_child, const Vec3& v_world,
                                 const Vec3& w_child, double t, const std::string& parent,
                                 const std::string& child);

/// Keyframe IMU poses as a path in `frame`, stamped at `t` (each pose at its keyframe time).
nav_msgs::Path toPathMsg(const KeyframeSnapshot& keyframes, double t, const std::string& frame);

/// An x y z intensity(0) cloud (pcl::PointXYZI layout, which RViz and PCL read).
sensor_msgs::PointCloud2 toCloudMsg(const registration::PointCloud& points, double t,
                                    const std::string& frame);

}  // namespace liosam::node
