#include "liosam/core/config.hpp"

#include <cmath>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <sstream>

#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <yaml-cpp/yaml.h>

#include "liosam/core/config_keys.hpp"

namespace liosam {

std::string toString(LidarType type) {
  switch (type) {
    case LidarType::Velodyne: return "velodyne";
    case LidarType::Ouster: return "ouster";
    case LidarType::Livox: return "livox";
    case LidarType::Hesai: return "hesai";
  }
  return "unknown";
}

namespace {

Mat3 rotationFromExtrinsic(const config_keys::KeyReader& r, const std::string& key) {
  const std::vector<double> v = r.vector(key, 9);
  Mat3 R;
  R << v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8];
  if ((R * R.transpose() - Mat3::Identity()).norm() > 1e-3 || R.determinant() < 0.0)
    throw ConfigError(r.where(key) + ": not a rotation matrix (must be orthonormal with det +1)");
  return R;
}

/// LIO-SAM's extrinsic keys, as its code uses them, translated to T_imu_lidar.
void readLioSamExtrinsic(const config_keys::KeyReader& r, ExtrinsicConfig& ext) {
  Mat3 R_lidar_imu = Mat3::Identity();
  Vec3 trans = Vec3::Zero();
  if (r.has("extrinsicRot")) R_lidar_imu = rotationFromExtrinsic(r, "extrinsicRot");
  if (r.has("extrinsicTrans")) {
    const auto t = r.vector("extrinsicTrans", 3);
    trans = Vec3(t[0], t[1], t[2]);
  }
  Mat3 R_rpy = R_lidar_imu;
  if (r.has("extrinsicRPY")) R_rpy = rotationFromExtrinsic(r, "extrinsicRPY");
  const Mat3 R_imu_lidar = R_lidar_imu.transpose();
  ext.T_imu_lidar.setIdentity();
  ext.T_imu_lidar.linear() = R_imu_lidar;
  ext.T_imu_lidar.translation() = -R_imu_lidar * trans;
  // Reported orientation q_r: LIO-SAM forms world_R_lidar = q_r * R_rpy^T, so
  // world_R_imu = q_r * R_rpy^T * R_lidar_imu.
  ext.R_orientation_correction = R_rpy.transpose() * R_lidar_imu;
}

void readOwnExtrinsic(const config_keys::KeyReader& r, ExtrinsicConfig& ext) {
  const YAML::Node node = r.node("T_imu_lidar");
  if (!node.IsMap()) throw ConfigError(r.where("T_imu_lidar") + ": must be a map with rotation and translation");
  const config_keys::KeyReader sub(node, r.source(), r.prefix() + "T_imu_lidar/", nullptr);
  ext.T_imu_lidar.setIdentity();
  if (sub.has("rotation")) ext.T_imu_lidar.linear() = rotationFromExtrinsic(sub, "rotation");
  if (sub.has("translation")) {
    const auto t = sub.vector("translation", 3);
    ext.T_imu_lidar.translation() = Vec3(t[0], t[1], t[2]);
  }
}

LidarType parseLidarType(const config_keys::KeyReader& r) {
  static const std::map<std::string, LidarType> kTypes = {{"velodyne", LidarType::Velodyne},
      {"ouster", LidarType::Ouster}, {"livox", LidarType::Livox}, {"hesai", LidarType::Hesai}};
  const std::string name = r.text("sensor");
  const auto it = kTypes.find(name);
  if (it == kTypes.end())
    throw ConfigError(r.where("sensor") + ": unknown sensor '" + name +
                      "' (velodyne, ouster, livox or hesai)");
  return it->second;
}

/// A noise density must be >= 0. Zero is not a physical IMU (the estimator would trust it
/// absolutely and diverge on the first real sample): it falls back to LIO-SAM's default for
/// the key, with a warning.
void noiseDensity(const config_keys::KeyReader& r, const char* key, double& value,
                  std::vector<std::string>& warnings) {
  const double fallback = value;
  r.number(key, value);
  if (value < 0.0) throw ConfigError(fmt::format("{}: must be >= 0 (got {})", r.where(key), value));
  if (value == 0.0) {
    value = fallback;
    warnings.push_back(
        fmt::format("{}: zero noise is not physical; using the default {:g}", r.where(key), value));
  }
}

void readAll(const config_keys::KeyReader& r, Config& c, std::vector<std::string>& warnings) {
  r.text("pointCloudTopic", c.topics.point_cloud);
  r.text("imuTopic", c.topics.imu);
  r.text("gpsTopic", c.topics.gps);
  if (r.has("sensor")) c.lidar.type = parseLidarType(r);
  r.positiveInt("N_SCAN", c.lidar.n_scan);
  r.positiveInt("Horizon_SCAN", c.lidar.horizon_scan);
  r.positiveInt("downsampleRate", c.lidar.downsample_rate);
  r.nonNegative("lidarMinRange", c.lidar.min_range);
  r.positive("lidarMaxRange", c.lidar.max_range);
  if (c.lidar.max_range <= c.lidar.min_range)
    throw ConfigError(r.where("lidarMaxRange") + ": must exceed lidarMinRange");
  r.positive("scanPeriod", c.lidar.scan_period);

  noiseDensity(r, "imuAccNoise", c.imu.acc_noise, warnings);
  noiseDensity(r, "imuGyrNoise", c.imu.gyr_noise, warnings);
  noiseDensity(r, "imuAccBiasN", c.imu.acc_bias_noise, warnings);
  noiseDensity(r, "imuGyrBiasN", c.imu.gyr_bias_noise, warnings);
  r.positive("imuGravity", c.imu.gravity);
  r.positive("imuRate", c.imu.rate);
  r.flag("useImuOrientation", c.imu.use_orientation);
  r.nonNegative("imuRPYWeight", c.imu.rpy_weight);

  if (r.has("T_imu_lidar")) {
    bool overridden = false;
    for (const char* key : {"extrinsicRot", "extrinsicTrans", "extrinsicRPY"})
      if (r.has(key)) {
        r.node(key);  // marks it as read: it is known, just not used
        overridden = true;
      }
    if (overridden)
      warnings.push_back(r.where("T_imu_lidar") + ": given together with extrinsicRot/RPY/Trans; T_imu_lidar wins");
    readOwnExtrinsic(r, c.extrinsic);
  } else {
    readLioSamExtrinsic(r, c.extrinsic);
  }

  r.positive("edgeThreshold", c.features.edge_threshold);
  r.positive("surfThreshold", c.features.surf_threshold);
  r.nonNegativeInt("edgeFeatureMinValidNum", c.features.edge_min_valid);
  r.nonNegativeInt("surfFeatureMinValidNum", c.features.surf_min_valid);
  r.positive("odometrySurfLeafSize", c.features.odometry_surf_leaf);
  r.positive("mappingCornerLeafSize", c.features.mapping_corner_leaf);
  r.positive("mappingSurfLeafSize", c.features.mapping_surf_leaf);

  r.positive("surroundingkeyframeAddingDistThreshold", c.mapping.keyframe_dist);
  r.positive("surroundingkeyframeAddingAngleThreshold", c.mapping.keyframe_angle);
  r.positive("surroundingKeyframeDensity", c.mapping.keyframe_density);
  r.nonNegative("surroundingKeyframeSearchRadius", c.mapping.search_radius);
  r.positiveInt("subKeyframeCount", c.mapping.sub_keyframes);
  r.nonNegative("mappingProcessInterval", c.mapping.process_interval);
  r.positiveInt("maxIterations", c.mapping.max_iterations);
  r.positive("z_tollerance", c.mapping.z_tolerance);
  r.positive("rotation_tollerance", c.mapping.rotation_tolerance);
  r.positiveInt("slidingWindowSize", c.mapping.window_size);
  r.flag("estimateGravityTilt", c.mapping.estimate_gravity);

  r.flag("loopClosureEnableFlag", c.loop.enable);
  r.flag("scanContextEnableFlag", c.loop.scan_context);
  r.positive("loopClosureFrequency", c.loop.frequency);
  r.positive("historyKeyframeSearchRadius", c.loop.search_radius);
  r.nonNegative("historyKeyframeSearchTimeDiff", c.loop.time_diff);
  r.positiveInt("historyKeyframeSearchNum", c.loop.search_num);
  r.positive("historyKeyframeFitnessScore", c.loop.fitness_score);

  r.flag("gpsEnableFlag", c.gps.enable);
  r.flag("useGpsElevation", c.gps.use_elevation);
  r.positive("gpsCovThreshold", c.gps.cov_threshold);
  r.positive("poseCovThreshold", c.gps.pose_cov_threshold);
  r.flag("useImuHeadingInitialization", c.gps.use_imu_heading_initialization);

  r.positive("mapSaveLeafSize", c.output.map_leaf);
  r.flag("saveKeyframeClouds", c.output.save_keyframe_clouds);
}

}  // namespace

Config parseConfig(const std::string& yaml_text, const std::string& source,
                   std::vector<std::string>* warnings_out) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(fmt::format("{}: not valid YAML (line {}: {})", source, e.mark.line + 1, e.msg));
  }
  // LIO-SAM nests everything under `lio_sam:`; a flat file is accepted too.
  // (yaml-cpp's Node assignment overwrites the referenced node, so `params` is bound once.)
  const bool nested = root.IsMap() && root["lio_sam"];
  const YAML::Node params = nested ? root["lio_sam"] : root;
  const std::string prefix = nested ? "lio_sam/" : "";
  if (nested) {
    for (const auto& kv : root)
      if (kv.first.as<std::string>() != "lio_sam")
        spdlog::warn("{}: top-level key '{}' ignored (parameters live under lio_sam:)", source,
                     kv.first.as<std::string>());
  }
  Config config;
  config.source = source;
  if (root.IsNull()) return config;
  if (!params.IsMap()) throw ConfigError(source + ": expected a map of parameters");

  std::set<std::string> used;
  const config_keys::KeyReader reader(params, source, prefix, &used);
  std::vector<std::string> warnings;
  readAll(reader, config, warnings);
  for (const auto& kv : params) {
    const std::string key = kv.first.as<std::string>();
    if (!used.count(key) && !config_keys::isIgnoredLioSamKey(key))
      warnings.push_back(fmt::format("{}: unknown key '{}{}' ignored", source, prefix, key));
  }
  for (const auto& w : warnings) spdlog::warn("{}", w);
  if (warnings_out) *warnings_out = warnings;
  return config;
}

Config loadConfig(const std::string& path, std::vector<std::string>* warnings) {
  std::ifstream in(path);
  if (!in) throw ConfigError(fmt::format("cannot read config '{}'", path));
  std::stringstream text;
  text << in.rdbuf();
  return parseConfig(text.str(), path, warnings);
}

}  // namespace liosam
