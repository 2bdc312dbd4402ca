#include "liosam/node/xmlrpc_yaml.hpp"

#include <ctime>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "liosam/core/config.hpp"

namespace liosam::node {
namespace {

/// What `rosparam load` puts on the server for a YAML node (PyYAML's typing: plain scalars
/// become bool, int or double when they read as one, quoted ones stay strings).
XmlRpc::XmlRpcValue fromYaml(const YAML::Node& node) {
  if (node.IsMap()) {
    XmlRpc::XmlRpcValue v;
    for (const auto& kv : node) v[kv.first.as<std::string>()] = fromYaml(kv.second);
    return v;
  }
  if (node.IsSequence()) {
    XmlRpc::XmlRpcValue v;
    v.setSize(static_cast<int>(node.size()));
    for (std::size_t i = 0; i < node.size(); ++i) v[static_cast<int>(i)] = fromYaml(node[i]);
    return v;
  }
  const std::string text = node.Scalar();
  if (node.Tag() == "!") return XmlRpc::XmlRpcValue(text);
  if (text == "true" || text == "false") return XmlRpc::XmlRpcValue(text == "true");
  try {
    std::size_t used = 0;
    const int i = std::stoi(text, &used);
    if (used == text.size()) return XmlRpc::XmlRpcValue(i);
  } catch (const std::exception&) {
  }
  try {
    std::size_t used = 0;
    const double d = std::stod(text, &used);
    if (used == text.size()) return XmlRpc::XmlRpcValue(d);
  } catch (const std::exception&) {
  }
  return XmlRpc::XmlRpcValue(text);
}

TEST(XmlRpcYaml, ServerTypesReachTheConfig) {
  XmlRpc::XmlRpcValue tree;
  tree["pointCloudTopic"] = std::string("/velodyne_points");
  tree["N_SCAN"] = 32;
  tree["imuAccNoise"] = 3.9939570888238808e-03;
  tree["lidarMaxRange"] = 120;  // an integer where a double is expected
  tree["loopClosureEnableFlag"] = false;
  XmlRpc::XmlRpcValue rot;
  rot.setSize(9);
  const int r[9] = {0, -1, 0, 1, 0, 0, 0, 0, 1};
  for (int i = 0; i < 9; ++i) rot[i] = r[i];
  tree["extrinsicRot"] = rot;
  const Config c = parseConfig(xmlRpcToYaml(tree, "lio_sam"), "test");
  EXPECT_EQ(c.topics.point_cloud, "/velodyne_points");
  EXPECT_EQ(c.lidar.n_scan, 32);
  EXPECT_EQ(c.imu.acc_noise, 3.9939570888238808e-03);  // exactly
  EXPECT_EQ(c.lidar.max_range, 120.0);
  EXPECT_FALSE(c.loop.enable);
  // extrinsicRot = R_lidar_imu, so R_imu_lidar is its transpose.
  EXPECT_EQ(c.extrinsic.T_imu_lidar.linear()(0, 1), 1.0);
  EXPECT_EQ(c.extrinsic.T_imu_lidar.linear()(1, 0), -1.0);
}

TEST(XmlRpcYaml, StringsStayStrings) {
  XmlRpc::XmlRpcValue tree;
  tree["flag_like"] = std::string("true");
  tree["number_like"] = std::string("1.5");
  const YAML::Node doc = YAML::Load(xmlRpcToYaml(tree, "root"));
  EXPECT_EQ(doc["root"]["flag_like"].Tag(), "!");
  EXPECT_EQ(doc["root"]["number_like"].Tag(), "!");
  EXPECT_EQ(doc["root"]["number_like"].as<std::string>(), "1.5");
}

TEST(XmlRpcYaml, ShippedParamsThroughTheServerEqualTheFile) {
  const std::string path = std::string(LIOSAM_SOURCE_DIR) + "/config/params.yaml";
  const YAML::Node file = YAML::LoadFile(path);
  const Config direct = loadConfig(path);
  const Config served = parseConfig(xmlRpcToYaml(fromYaml(file["lio_sam"]), "lio_sam"), "server");
  EXPECT_EQ(served.topics.point_cloud, direct.topics.point_cloud);
  EXPECT_EQ(served.topics.imu, direct.topics.imu);
  EXPECT_EQ(served.lidar.n_scan, direct.lidar.n_scan);
  EXPECT_EQ(served.lidar.horizon_scan, direct.lidar.horizon_scan);
  EXPECT_EQ(served.imu.acc_noise, direct.imu.acc_noise);
  EXPECT_EQ(served.imu.gyr_bias_noise, direct.imu.gyr_bias_noise);
  EXPECT_EQ(served.imu.gravity, direct.imu.gravity);
  EXPECT_EQ(served.extrinsic.T_imu_lidar.matrix(), direct.extrinsic.T_imu_lidar.matrix());
  EXPECT_EQ(served.features.edge_threshold, direct.features.edge_threshold);
  EXPECT_EQ(served.mapping.keyframe_dist, direct.mapping.keyframe_dist);
  EXPECT_EQ(served.mapping.window_size, direct.mapping.window_size);
  EXPECT_EQ(served.loop.enable, direct.loop.enable);
  EXPECT_EQ(served.gps.cov_threshold, direct.gps.cov_threshold);
  EXPECT_EQ(served.output.map_leaf, direct.output.map_leaf);
}

TEST(XmlRpcYaml, UnrepresentableValuesNameTheirKey) {
  XmlRpc::XmlRpcValue tree;
  std::tm when{};
  tree["nested"]["stamp"] = XmlRpc::XmlRpcValue(&when);
  try {
    xmlRpcToYaml(tree, "lio_sam");
    FAIL() << "a DateTime has no YAML form here";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("lio_sam/nested/stamp"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace liosam::node
