#include "liosam/node/node.hpp"

#include <fmt/format.h>
#include <std_msgs/Float64.h>

#include "liosam/graph/gps_converter.hpp"
#include "liosam/io/pointcloud2_decoder.hpp"
#include "liosam/io/ros_conversions.hpp"
#include "liosam/node/loop_markers.hpp"
#include "liosam/node/map_saver.hpp"
#include "liosam/node/ros_messages.hpp"
#include "liosam/output/json_file.hpp"

namespace liosam::node {
namespace {

constexpr double kImuHistory = 5.0;  // s of IMU kept for IMU-odometry resets

void publishSeconds(const ros::Publisher& pub, double seconds) {
  std_msgs::Float64 msg;
  msg.data = seconds;
  pub.publish(msg);
}

}  // namespace

LioSamNode::LioSamNode(const ros::NodeHandle& nh, const ros::NodeHandle& private_nh)
    : nh_(nh),
      private_nh_(private_nh),
      setup_(readNodeSetup(nh_, private_nh_)),
      queue_(static_cast<std::size_t>(setup_.params.max_queued_scans)),
      imu_buffer_(setup_.config.imu) {
  const NodeParams& p = setup_.params;
  if (!p.trajectory_file.empty()) trajectory_.emplace(p.trajectory_file, TrajectoryFormat::Tum);

  imu_odometry_pub_ = nh_.advertise<nav_msgs::Odometry>("odometry/imu", 2000);
  odometry_pub_ = nh_.advertise<nav_msgs::Odometry>("lio_sam/mapping/odometry", 100);
  path_pub_ = nh_.advertise<nav_msgs::Path>("lio_sam/mapping/path", 1);
  registered_pub_ = nh_.advertise<sensor_msgs::PointCloud2>("lio_sam/mapping/cloud_registered", 10);
  loops_pub_ = nh_.advertise<visualization_msgs::MarkerArray>("lio_sam/mapping/loop_closure_constraints", 1);
  lag_pub_ = nh_.advertise<std_msgs::Float64>("lio_sam/mapping/lag", 100);
  latency_pub_ = nh_.advertise<std_msgs::Float64>("lio_sam/mapping/latency", 100);
  publishStaticFrames();

  ros::NodeHandle service_nh(nh_);
  service_nh.setCallbackQueue(&service_queue_);
  save_map_srv_ = service_nh.advertiseService("lio_sam/save_map", &LioSamNode::onSaveMap, this);
  service_spinner_ = std::make_unique<ros::AsyncSpinner>(1, &service_queue_);
  service_spinner_->start();

  maps_ = std::make_unique<MapPublisher>(nh_, keyframes_, setup_);
  estimator_ = std::make_unique<OnlineEstimator>(
      setup_.config, queue_, [this](const ProcessedScan& s) { onResult(s); }, p.max_imu_hold,
      p.gps_reorder_window);
  const ros::TransportHints hints = ros::TransportHints().tcpNoDelay();
  // Subscriber queues are deep so that roscpp itself never drops: dropping is the
  // InputQueue's job, where it is counted.
  cloud_sub_ = nh_.subscribe(setup_.config.topics.point_cloud, 50, &LioSamNode::onCloud, this, hints);
  imu_sub_ = nh_.subscribe(setup_.config.topics.imu, 4000, &LioSamNode::onImu, this, hints);
  if (setup_.config.gps.enable)
    gps_sub_ = nh_.subscribe(setup_.config.topics.gps, 1000, &LioSamNode::onGps, this, hints);
  ROS_INFO("liosam_node: %s -> points '%s', IMU '%s', GPS %s; up to %d scans queued",
           setup_.config.source.c_str(), cloud_sub_.getTopic().c_str(), imu_sub_.getTopic().c_str(),
           setup_.config.gps.enable ? ("'" + gps_sub_.getTopic() + "'").c_str() : "off (gpsEnableFlag)",
           p.max_queued_scans);
}

LioSamNode::~LioSamNode() { shutdown(); }

void LioSamNode::publishStaticFrames() {
  const NodeParams& p = setup_.params;
  std::vector<geometry_msgs::TransformStamped> frames;
  const double now = ros::Time::now().toSec();
  if (p.map_frame != p.odom_frame)
    frames.push_back(toTransformMsg(Pose::Identity(), now, p.map_frame, p.odom_frame));
  if (p.lidar_frame != p.base_frame)
    frames.push_back(toTransformMsg(setup_.config.extrinsic.T_imu_lidar, now, p.base_frame, p.lidar_frame));
  if (!frames.empty()) static_tf_.sendTransform(frames);
}

void LioSamNode::onCloud(const sensor_msgs::PointCloud2::ConstPtr& msg) {
  QueuedScan queued;
  queued.received = Clock::now();
  try {
    queued.scan = io::decodeCloud(*msg, cloud_sub_.getTopic()).scan;
  } catch (const std::exception& e) {  // DecodeError, or a stamp ROS cannot hold
    ++clouds_unusable_;
    ROS_WARN_THROTTLE(5.0, "liosam_node: cloud skipped: %s", e.what());
    return;
  }
  if (const auto dropped = queue_.pushScan(std::move(queued)))
    ROS_WARN_THROTTLE(2.0, "liosam_node: estimator behind, dropped the scan at t=%.3f (%zu dropped so far)",
                      *dropped, queue_.stats().scans_dropped);
}

void LioSamNode::onImu(const sensor_msgs::Imu::ConstPtr& msg) {
  const auto sample = io::toImuSample(*msg);
  if (!sample) {
    ++imu_unusable_;
    ROS_WARN_THROTTLE(5.0, "liosam_node: non-finite IMU sample at t=%.6f on '%s' skipped",
                      msg->header.stamp.toSec(), imu_sub_.getTopic().c_str());
    return;
  }
  queue_.pushImu(*sample);
  try {
    publishImuOdometry(*sample);
  } catch (const std::exception& e) {
    ROS_WARN_THROTTLE(5.0, "liosam_node: no IMU odometry at t=%.6f: %s", sample->t, e.what());
  }
}

void LioSamNode::onGps(const ros::MessageEvent<const AnyMessage>& event) {
  const auto& header = event.getConnectionHeader();
  const auto type = header.find("type");
  const std::string datatype = type != header.end() ? type->second : "(no type)";
  std::optional<GpsFix> fix;
  try {
    fix = decodeGps(*event.getMessage(), datatype, graph::unknownFixVariance(setup_.config));
  } catch (const std::exception& e) {  // another type, or bytes that do not hold it
    ++gps_unusable_;
    ROS_WARN_THROTTLE(5.0, "liosam_node: GPS message on '%s' from %s skipped: %s", gps_sub_.getTopic().c_str(),
                      event.getPublisherName().c_str(), e.what());
    return;
  }
  if (!fix) {
    ++gps_unusable_;
    ROS_WARN_THROTTLE(5.0, "liosam_node: GPS message with non-finite values on '%s' skipped",
                      gps_sub_.getTopic().c_str());
    return;
  }
  queue_.pushGps(*fix);
}

void LioSamNode::publishImuOdometry(const ImuSample& imu) {
  std::optional<std::pair<imu::NavState, Vec3>> state;
  {
    std::lock_guard<std::mutex> lock(state_mutex_);
    state.swap(new_state_);
  }
  if (state) imu_odometry_.reset(state->first, state->second, imu_buffer_);
  if (!imu_buffer_.push(imu)) return;  // out of order or duplicate: counted by the buffer
  imu_buffer_.pruneBefore(imu.t - kImuHistory);
  const auto out = imu_odometry_.update(imu);
  if (!out) return;
  const NodeParams& p = setup_.params;
  imu_odometry_pub_.publish(toOdometryMsg(out->T_world_imu, out->velocity, out->angular_velocity,
                                          out->t, p.odom_frame, p.base_frame));
  tf_.sendTransform(toTransformMsg(out->T_world_imu, out->t, p.odom_frame, p.base_frame));
  ++imu_odometry_published_;
}

void LioSamNode::onResult(const ProcessedScan& processed) {
  const odometry::ScanResult& r = processed.result;
  const NodeParams& p = setup_.params;
  if (trajectory_) trajectory_->write({r.stamp, r.T_world_imu_at_stamp});
  // Pose only, as LIO-SAM's mapping odometry (the state's velocity is at the scan end, not at
  // the stamp); velocities are on odometry/imu.
  odometry_pub_.publish(toOdometryMsg(r.T_world_imu_at_stamp, Vec3::Zero(), Vec3::Zero(), r.stamp,
                                      p.odom_frame, p.base_frame));
  {
    std::lock_guard<std::mutex> lock(state_mutex_);
    new_state_.emplace(r.state, r.gravity);
  }

  // Delays are measured for scans processed online; those finished at shutdown waited for it.
  const ros::Time now = ros::Time::now();
  const bool measured = !processed.at_end;
  const bool clock_running = !now.isZero();
  const double lag = now.toSec() - r.stamp;
  if (measured && clock_running) publishSeconds(lag_pub_, lag);
  if (measured) publishSeconds(latency_pub_, processed.latency);
  {
    std::lock_guard<std::mutex> lock(stats_mutex_);
    if (measured && clock_running) lag_.add(lag);
    if (measured) latency_.add(processed.latency);
    scan_stats_.add(r);
  }

  last_stamp_ = r.stamp;
  publishKeyframes(processed.system, r.stamp);
  if (r.keyframe_id && registered_pub_.getNumSubscribers() > 0) {
    const StoredKeyframe kf = keyframes_.snapshot().at(static_cast<std::size_t>(*r.keyframe_id));
    registered_pub_.publish(toCloudMsg(registration::transformCloud(kf.clouds->cloud, kf.T_world_lidar),
                                       r.stamp, p.odom_frame));
  }
}

void LioSamNode::publishKeyframes(const pipeline::LioSamSystem& system, double stamp) {
  publishLoopMarkers(system, stamp);
  if (!keyframes_.update(system.keyframes(), system.keyframePoses())) return;
  maps_->keyframesChanged(stamp);
  path_pub_.publish(toPathMsg(keyframes_.snapshot(), stamp, setup_.params.odom_frame));
}

void LioSamNode::publishLoopMarkers(const pipeline::LioSamSystem& system, double stamp) {
  const std::size_t loops = system.graphCounters().loops.accepted;
  const std::size_t corrections = system.corrections();
  if (loops == markers_loops_ && corrections == markers_corrections_) return;
  markers_loops_ = loops;
  markers_corrections_ = corrections;
  if (loops == 0) return;  // a GPS correction before any loop: nothing to draw
  loops_pub_.publish(loopMarkers(system.graph().poseGraph().edges(), system.keyframePoses(), stamp,
                                 setup_.params.odom_frame));
}

bool LioSamNode::onSaveMap(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& response) {
  std::string folder = setup_.params.save_directory;
  double resolution = setup_.config.output.map_leaf;
  private_nh_.getParam("save_map_directory", folder);
  private_nh_.getParam("save_map_resolution", resolution);
  try {
    const SavedMap saved = saveMap(keyframes_.snapshot(), folder, resolution);
    response.success = true;
    response.message = fmt::format("{} points at {:g} m: {}", saved.cloud_points, resolution,
                                   fmt::join(saved.files, ", "));
    ROS_INFO("liosam_node: save_map wrote %s", response.message.c_str());
  } catch (const std::exception& e) {
    response.success = false;
    response.message = e.what();
    ROS_ERROR("liosam_node: %s", e.what());
  }
  return true;
}

nlohmann::json LioSamNode::summary() const {
  const InputQueueStats q = queue_.stats();
  const odometry::OdometryCounters c = estimator_->counters();
  std::lock_guard<std::mutex> lock(stats_mutex_);
  nlohmann::json s;
  s["config"] = setup_.config.source;
  s["scans_received"] = q.scans_in;
  s["scans_dropped"] = q.scans_dropped;
  s["scans_processed"] = scan_stats_.scans();
  s["clouds_unusable"] = clouds_unusable_.load();
  s["imu_received"] = q.imu_in;
  s["imu_unusable"] = imu_unusable_.load();
  s["gps_received"] = q.gps_in;
  s["gps_unusable"] = gps_unusable_.load();
  s["gps_late"] = estimator_->lateGps();
  s["imu_odometry_published"] = imu_odometry_published_.load();
  s["max_measurements_waiting"] = q.max_measurements_waiting;
  s["max_scans_waiting"] = q.max_scans_waiting;
  s["max_queued_scans"] = setup_.params.max_queued_scans;
  s["scans_out_of_order"] = estimator_->scansOutOfOrder();
  s["failed"] = estimator_->failed();
  s["lag_seconds"] = lag_.toJson();
  s["latency_seconds"] = latency_.toJson();
  s["timings"] = scan_stats_.toJson();
  s["odometry"] = pipeline::countersToJson(c);
  s["graph"] = pipeline::graphCountersToJson(estimator_->graphCounters());
  return s;
}

void LioSamNode::shutdown() {
  if (shut_down_) return;
  shut_down_ = true;
  cloud_sub_.shutdown();
  imu_sub_.shutdown();
  gps_sub_.shutdown();
  estimator_->finish();
  // The end of the stream may still have moved keyframes (the graph's last look for GPS):
  // the path, the markers and the map saved below show the final graph.
  if (!estimator_->failed()) {
    try {
      publishKeyframes(estimator_->system(), last_stamp_);
    } catch (const std::exception& e) {
      ROS_ERROR("liosam_node: final keyframes not published: %s", e.what());
    }
  }
  maps_->stop();
  service_spinner_->stop();
  save_map_srv_.shutdown();
  if (setup_.params.save_on_exit) {
    try {
      const SavedMap saved = saveMap(keyframes_.snapshot(), setup_.params.save_directory,
                                     setup_.config.output.map_leaf);
      ROS_INFO("liosam_node: map saved at exit: %s", fmt::format("{}", fmt::join(saved.files, ", ")).c_str());
    } catch (const std::exception& e) {
      ROS_ERROR("liosam_node: map not saved at exit: %s", e.what());
    }
  }
  const nlohmann::json s = summary();
  const nlohmann::json& g = s["graph"];
  ROS_INFO("liosam_node: %zu scans received, %zu dropped, %zu processed, %zu keyframes; latency mean %.3f s, "
           "max %.3f s; GPS %zu received, %zu factors added, %zu rejected; loops %zu added, %zu rejected",
           s["scans_received"].get<std::size_t>(), s["scans_dropped"].get<std::size_t>(),
           s["scans_processed"].get<std::size_t>(), s["odometry"]["keyframes"].get<std::size_t>(),
           latency_.mean(), latency_.max(), s["gps_received"].get<std::size_t>(),
           g["gps"]["added"].get<std::size_t>(), g["gps"]["rejected"].get<std::size_t>(),
           g["loops"]["added"].get<std::size_t>(), g["loops"]["rejected"].get<std::size_t>());
  if (!setup_.params.summary_file.empty()) {
    try {
      writeJson(setup_.params.summary_file, s);
    } catch (const std::exception& e) {
      ROS_ERROR("liosam_node: summary not written: %s", e.what());
    }
  }
}

}  // namespace liosam::node
