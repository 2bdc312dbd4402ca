#pragma once
// liosam_node: LIO-SAM's ROS1 interface on top of the shared estimator.
//
// Threads:
//   sensor callbacks (one spinner thread, so arrival order is kept): decode, push into the
//     InputQueue (IMU, GPS, scans), and publish IMU-rate odometry -- never wait for the
//     estimator;
//   processing (OnlineEstimator): the estimator and its global graph, then mapping odometry,
//     path, registered cloud, loop markers, lag and the trajectory file;
//   maps (MapPublisher): local and global map clouds from a KeyframeStore copy;
//   service (own callback queue): save_map, from the same copy.
//
// Subscribed: pointCloudTopic, imuTopic and, when gpsEnableFlag is set, gpsTopic
// (nav_msgs/Odometry or sensor_msgs/NavSatFix, see gps_message.hpp).
// Published (names as LIO-SAM's, relative to the node's namespace):
//   odometry/imu                      nav_msgs/Odometry, one per IMU sample, odom -> base_link
//   lio_sam/mapping/odometry          nav_msgs/Odometry, per processed scan at its stamp: the
//                                     estimate when it was processed (trajectory_online.tum
//                                     of `liosam run`); after a loop or GPS correction the
//                                     following scans are in the corrected frame, so it jumps
//                                     (map -> odom stays identity, as in LIO-SAM)
//   lio_sam/mapping/path              nav_msgs/Path of the keyframes at the graph's poses
//   lio_sam/mapping/loop_closure_constraints  visualization_msgs/MarkerArray (loop_markers.hpp),
//                                     when a loop was added or the graph moved the keyframes
//   lio_sam/mapping/map_local         PointCloud2, edges + planes of the local map
//   lio_sam/mapping/map_global        PointCloud2, keyframe clouds (globalMapVisualization*);
//                                     both maps at the graph's poses
//   lio_sam/mapping/cloud_registered  PointCloud2, each new keyframe's cloud in odom
//   lio_sam/mapping/lag               std_msgs/Float64, ROS now - scan stamp at publication (s)
//   lio_sam/mapping/latency           std_msgs/Float64, wall s from the scan's arrival to its odometry
//   TF odom -> base_link (IMU rate), static map -> odom (identity) and base_link -> lidar.
// Service lio_sam/save_map (std_srvs/Trigger; see onSaveMap).
#include <atomic>
#include <memory>
#include <mutex>
#include <optional>
#include <utility>

#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/PointCloud2.h>
#include <std_srvs/Trigger.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <tf2_ros/transform_broadcaster.h>

#include <nlohmann/json.hpp>

#include "liosam/imu/imu_buffer.hpp"
#include "liosam/imu/imu_odometry.hpp"
#include "liosam/node/gps_message.hpp"
#include "liosam/node/input_queue.hpp"
#include "liosam/node/keyframe_store.hpp"
#include "liosam/node/lag_stats.hpp"
#include "liosam/node/map_publisher.hpp"
#include "liosam/node/node_params.hpp"
#include "liosam/node/online_estimator.hpp"
#include "liosam/output/trajectory_file.hpp"
#include "liosam/pipeline/run_summary.hpp"

namespace liosam::node {

class LioSamNode {
 public:
  /// Reads the configuration (throws ConfigError), advertises, subscribes, starts threads.
  LioSamNode(const ros::NodeHandle& nh, const ros::NodeHandle& private_nh);
  ~LioSamNode();
  LioSamNode(const LioSamNode&) = delete;
  LioSamNode& operator=(const LioSamNode&) = delete;

  /// Unsubscribes, lets the estimator finish what is queued, stops the threads, saves the map
  /// when savePCD is set and writes/logs the summary. Idempotent; call before ros::shutdown().
  void shutdown();
  /// The processing thread stopped on an error.
  bool failed() const { return estimator_->failed(); }

 private:
  void onCloud(const sensor_msgs::PointCloud2::ConstPtr& msg);
  void onImu(const sensor_msgs::Imu::ConstPtr& msg);
  void onGps(const ros::MessageEvent<const AnyMessage>& event);
  void publishImuOdometry(const ImuSample& imu);
  void onResult(const ProcessedScan& processed);
  /// Loop markers when the graph gained a loop or moved the keyframes since the last call.
  void publishLoopMarkers(const pipeline::LioSamSystem& system, double stamp);
  /// Path, maps and loop markers from the keyframes and graph poses of `system`.
  void publishKeyframes(const pipeline::LioSamSystem& system, double stamp);
  /// Saves into the private parameter ~save_map_directory (else savePCDDirectory) with the
  /// voxel leaf ~save_map_resolution (else mapSaveLeafSize), both read at each call.
  bool onSaveMap(std_srvs::Trigger::Request& request, std_srvs::Trigger::Response& response);
  void publishStaticFrames();
  nlohmann::json summary() const;

  ros::NodeHandle nh_, private_nh_;
  NodeSetup setup_;
  InputQueue queue_;
  KeyframeStore keyframes_;
  std::optional<TrajectoryWriter> trajectory_;

  // Callback thread only: IMU-rate odometry from the newest optimized state.
  imu::ImuBuffer imu_buffer_;
  imu::ImuOdometry imu_odometry_;
  std::mutex state_mutex_;
  /// Set by the processing thread: the newest optimized state and the gravity it goes with.
  std::optional<std::pair<imu::NavState, Vec3>> new_state_;

  std::atomic<std::size_t> imu_unusable_{0}, clouds_unusable_{0}, gps_unusable_{0},
      imu_odometry_published_{0};

  // Processing thread only (then shutdown, after it ended): what the loop markers last
  // showed, the newest scan's stamp.
  std::size_t markers_loops_ = 0, markers_corrections_ = 0;
  double last_stamp_ = 0.0;
  mutable std::mutex stats_mutex_;
  LagStats lag_, latency_;
  pipeline::RunStatistics scan_stats_;

  ros::Publisher imu_odometry_pub_, odometry_pub_, path_pub_, registered_pub_, loops_pub_, lag_pub_,
      latency_pub_;
  tf2_ros::TransformBroadcaster tf_;
  tf2_ros::StaticTransformBroadcaster static_tf_;

  ros::CallbackQueue service_queue_;
  std::unique_ptr<ros::AsyncSpinner> service_spinner_;
  ros::ServiceServer save_map_srv_;

  std::unique_ptr<MapPublisher> maps_;

  std::unique_ptr<OnlineEstimator> estimator_;
  ros::Subscriber cloud_sub_, imu_sub_, gps_sub_;
  bool shut_down_ = false;
};

}  // namespace liosam::node
