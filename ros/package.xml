<?xml version="1.0"?>
<!-- Lets roslaunch find liosam_node: the build folder <build>/ros is this package
     (ROS_PACKAGE_PATH=<build>/ros roslaunch liosam run.launch). It is not a catkin package. -->
<package format="2">
  <name>liosam</name>
  <version>0.1.0</version>
  <description>LIO-SAM lidar-inertial odometry and mapping (liosam), ROS1 node</description>
  <maintainer email="liosam@example.org">liosam</maintainer>
  <license>BSD</license>
  <depend>roscpp</depend>
  <depend>sensor_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>std_msgs</depend>
  <depend>std_srvs</depend>
  <depend>tf2_ros</depend>
  <depend>visualization_msgs</depend>
</package>
