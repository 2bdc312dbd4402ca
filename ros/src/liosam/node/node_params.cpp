#include "liosam/node/node_params.hpp"

#include <cstdlib>

#include <fmt/format.h>

#include "liosam/node/xmlrpc_yaml.hpp"

namespace liosam::node {
namespace {

Config readConfig(const ros::NodeHandle& nh, const ros::NodeHandle& pnh) {
  std::string file;
  if (pnh.getParam("config_file", file) && !file.empty()) return loadConfig(file);
  XmlRpc::XmlRpcValue tree;
  const std::string key = nh.resolveName("lio_sam");
  if (!nh.getParam("lio_sam", tree) || tree.getType() != XmlRpc::XmlRpcValue::TypeStruct)
    throw ConfigError(fmt::format(
        "no parameters under '{}' and no ~config_file: run `rosparam load config/params.yaml` "
        "(or roslaunch run.launch) or set {}/config_file", key, pnh.getNamespace()));
  return parseConfig(xmlRpcToYaml(tree, "lio_sam"), "parameter server " + key);
}

template <typename T>
void positive(const ros::NodeHandle& nh, const std::string& key, T& value) {
  nh.param(key, value, value);
  if (!(value > 0))
    throw ConfigError(fmt::format("parameter '{}' must be > 0 (got {})", nh.resolveName(key), value));
}

}  // namespace

NodeSetup readNodeSetup(const ros::NodeHandle& nh, const ros::NodeHandle& pnh) {
  NodeSetup setup;
  setup.config = readConfig(nh, pnh);
  NodeParams& p = setup.params;
  nh.param<std::string>("lio_sam/lidarFrame", p.lidar_frame, p.lidar_frame);
  nh.param<std::string>("lio_sam/baselinkFrame", p.base_frame, p.base_frame);
  nh.param<std::string>("lio_sam/odometryFrame", p.odom_frame, p.odom_frame);
  nh.param<std::string>("lio_sam/mapFrame", p.map_frame, p.map_frame);
  positive(nh, "lio_sam/globalMapVisualizationSearchRadius", p.global_map_radius);
  nh.param("lio_sam/globalMapVisualizationPoseDensity", p.global_map_density, p.global_map_density);
  nh.param("lio_sam/globalMapVisualizationLeafSize", p.global_map_leaf, p.global_map_leaf);
  nh.param("lio_sam/savePCD", p.save_on_exit, p.save_on_exit);
  std::string relative;
  if (nh.getParam("lio_sam/savePCDDirectory", relative) && !relative.empty()) {
    const char* home = std::getenv("HOME");
    p.save_directory = std::string(home != nullptr ? home : "") + relative;
  }
  if (p.save_on_exit && p.save_directory.empty())
    throw ConfigError(fmt::format("'{}' is true but '{}' is not set", nh.resolveName("lio_sam/savePCD"),
                                  nh.resolveName("lio_sam/savePCDDirectory")));

  pnh.param<std::string>("trajectory_file", p.trajectory_file, p.trajectory_file);
  pnh.param<std::string>("summary_file", p.summary_file, p.summary_file);
  positive(pnh, "max_queued_scans", p.max_queued_scans);
  positive(pnh, "max_imu_hold", p.max_imu_hold);
  pnh.param("gps_reorder_window", p.gps_reorder_window, p.gps_reorder_window);
  if (!(p.gps_reorder_window >= 0.0 && p.gps_reorder_window < p.max_imu_hold))
    throw ConfigError(fmt::format("parameter '{}' must be in [0, ~max_imu_hold) (got {})",
                                  pnh.resolveName("gps_reorder_window"), p.gps_reorder_window));
  positive(pnh, "local_map_period", p.local_map_period);
  positive(pnh, "global_map_period", p.global_map_period);
  if (p.lidar_frame.empty() || p.base_frame.empty() || p.odom_frame.empty() || p.map_frame.empty())
    throw ConfigError("frame names (lio_sam/lidarFrame, baselinkFrame, odometryFrame, mapFrame) must not be empty");
  return setup;
}

}  // namespace liosam::node
