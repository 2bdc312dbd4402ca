// liosam_node: the ROS1 node. See node.hpp for topics, threads and parameters.
//   rosparam load config/params.yaml && liosam_node [_trajectory_file:=traj.tum]
// SIGINT/SIGTERM stop it cleanly: input stops, queued scans are processed, the summary is
// written, then ROS shuts down. Exit code 0, 1 when processing failed, 2 for a bad config.
#include <malloc.h>

#include <atomic>
#include <csignal>

#include <ros/ros.h>

#include "liosam/node/node.hpp"

namespace {

std::atomic<bool> g_stop{false};

void requestStop(int) { g_stop = true; }

}  // namespace

int main(int argc, char** argv) {
  // As the liosam program: keep the per-scan cloud buffers instead of returning them to the
  // kernel after every scan (apps/main.cpp).
  mallopt(M_MMAP_THRESHOLD, 64 << 20);
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
  ros::init(argc, argv, "liosam_node", ros::init_options::NoSigintHandler);
  std::signal(SIGINT, requestStop);
  std::signal(SIGTERM, requestStop);
  ros::NodeHandle nh;
  ros::NodeHandle private_nh("~");
  int code = 0;
  try {
    liosam::node::LioSamNode node(nh, private_nh);
    // One thread for the sensor callbacks keeps them in arrival order.
    ros::AsyncSpinner spinner(1);
    spinner.start();
    while (!g_stop && ros::ok() && !node.failed()) ros::WallDuration(0.05).sleep();
    spinner.stop();
    code = node.failed() ? 1 : 0;
    node.shutdown();
  } catch (const liosam::ConfigError& e) {
    ROS_FATAL("liosam_node: %s", e.what());
    code = 2;
  } catch (const std::exception& e) {
    ROS_FATAL("liosam_node: %s", e.what());
    code = 1;
  }
  ros::shutdown();
  return code;
}
