#include "liosam/core/config.hpp"

#include <gtest/gtest.h>

#include "liosam/core/so3.hpp"

namespace liosam {
namespace {

// The parameter block of the original LIO-SAM params.yaml (values as shipped upstream).
const char* kLioSamParams = R"(
lio_sam:
  pointCloudTopic: "points_raw"
  imuTopic: "imu_correct"
  odomTopic: "odometry/imu"
  gpsTopic: "odometry/gpsz"
  lidarFrame: "base_link"
  baselinkFrame: "base_link"
  odometryFrame: "odom"
  mapFrame: "map"
  useImuHeadingInitialization: true
  useGpsElevation: false
  gpsCovThreshold: 2.0
  poseCovThreshold: 25.0
  savePCD: false
  savePCDDirectory: "/Downloads/LOAM/"
  sensor: velodyne
  N_SCAN: 16
  Horizon_SCAN: 1800
  downsampleRate: 1
  lidarMinRange: 1.0
  lidarMaxRange: 1000.0
  imuAccNoise: 3.9939570888238808e-03
  imuGyrNoise: 1.5636343949698187e-03
  imuAccBiasN: 6.4356659353532566e-05
  imuGyrBiasN: 3.5640318696367613e-05
  imuGravity: 9.80511
  imuRPYWeight: 0.01
  extrinsicTrans: [0.0, 0.0, 0.0]
  extrinsicRot: [-1, 0, 0, 0, 1, 0, 0, 0, -1]
  extrinsicRPY: [0,  1, 0, -1, 0, 0, 0, 0, 1]
  edgeThreshold: 1.0
  surfThreshold: 0.1
  edgeFeatureMinValidNum: 10
  surfFeatureMinValidNum: 100
  odometrySurfLeafSize: 0.4
  mappingCornerLeafSize: 0.2
  mappingSurfLeafSize: 0.4
  z_tollerance: 1000
  rotation_tollerance: 1000
  numberOfCores: 4
  mappingProcessInterval: 0.15
  surroundingkeyframeAddingDistThreshold: 1.0
  surroundingkeyframeAddingAngleThreshold: 0.2
  surroundingKeyframeDensity: 2.0
  surroundingKeyframeSearchRadius: 50.0
  loopClosureEnableFlag: true
  loopClosureFrequency: 1.0
  surroundingKeyframeSize: 50
  historyKeyframeSearchRadius: 15.0
  historyKeyframeSearchTimeDiff: 30.0
  historyKeyframeSearchNum: 25
  historyKeyframeFitnessScore: 0.3
  globalMapVisualizationSearchRadius: 1000.0
  globalMapVisualizationPoseDensity: 10.0
  globalMapVisualizationLeafSize: 1.0
)";

std::string withKey(const std::string& line) { return "lio_sam:\n  " + line + "\n"; }

void expectError(const std::string& yaml, const std::string& needle) {
  try {
    parseConfig(yaml, "test.yaml");
    FAIL() << "expected ConfigError for: " << yaml;
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

TEST(Config, OriginalLioSamFileLoadsWithoutWarnings) {
  std::vector<std::string> warnings;
  const Config c = parseConfig(kLioSamParams, "params.yaml", &warnings);
  EXPECT_TRUE(warnings.empty()) << warnings.front();
  EXPECT_EQ(c.topics.imu, "imu_correct");
  EXPECT_EQ(c.topics.gps, "odometry/gpsz");
  EXPECT_EQ(c.lidar.n_scan, 16);
  EXPECT_DOUBLE_EQ(c.mapping.process_interval, 0.15);
  EXPECT_EQ(c.loop.search_num, 25);
  EXPECT_TRUE(c.gps.use_imu_heading_initialization);
}

TEST(Config, ShippedParamsLoadWithoutWarnings) {
  std::vector<std::string> warnings;
  const Config c = loadConfig(std::string(LIOSAM_SOURCE_DIR) + "/config/params.yaml", &warnings);
  EXPECT_TRUE(warnings.empty()) << warnings.front();
  EXPECT_EQ(c.mapping.sub_keyframes, 25);
  EXPECT_EQ(c.loop.search_num, 12);
  EXPECT_DOUBLE_EQ(c.mapping.process_interval, 0.0);
  EXPECT_TRUE(c.extrinsic.T_imu_lidar.isApprox(Pose::Identity()));
  // The built-in defaults (used without --config) are the shipped file's values.
  const Config d;
  EXPECT_EQ(c.topics.point_cloud, d.topics.point_cloud);
  EXPECT_EQ(c.topics.imu, d.topics.imu);
  EXPECT_EQ(c.topics.gps, d.topics.gps);
  EXPECT_EQ(c.lidar.n_scan, d.lidar.n_scan);
  EXPECT_EQ(c.lidar.horizon_scan, d.lidar.horizon_scan);
  EXPECT_EQ(c.lidar.downsample_rate, d.lidar.downsample_rate);
  EXPECT_DOUBLE_EQ(c.lidar.min_range, d.lidar.min_range);
  EXPECT_DOUBLE_EQ(c.lidar.max_range, d.lidar.max_range);
  EXPECT_DOUBLE_EQ(c.lidar.scan_period, d.lidar.scan_period);
  EXPECT_DOUBLE_EQ(c.imu.acc_noise, d.imu.acc_noise);
  EXPECT_DOUBLE_EQ(c.imu.gyr_noise, d.imu.gyr_noise);
  EXPECT_DOUBLE_EQ(c.imu.acc_bias_noise, d.imu.acc_bias_noise);
  EXPECT_DOUBLE_EQ(c.imu.gyr_bias_noise, d.imu.gyr_bias_noise);
  EXPECT_DOUBLE_EQ(c.imu.gravity, d.imu.gravity);
  EXPECT_DOUBLE_EQ(c.imu.rate, d.imu.rate);
  EXPECT_EQ(c.imu.use_orientation, d.imu.use_orientation);
  EXPECT_DOUBLE_EQ(c.features.edge_threshold, d.features.edge_threshold);
  EXPECT_DOUBLE_EQ(c.features.surf_threshold, d.features.surf_threshold);
  EXPECT_EQ(c.features.edge_min_valid, d.features.edge_min_valid);
  EXPECT_EQ(c.features.surf_min_valid, d.features.surf_min_valid);
  EXPECT_DOUBLE_EQ(c.features.odometry_surf_leaf, d.features.odometry_surf_leaf);
  EXPECT_DOUBLE_EQ(c.features.mapping_corner_leaf, d.features.mapping_corner_leaf);
  EXPECT_DOUBLE_EQ(c.features.mapping_surf_leaf, d.features.mapping_surf_leaf);
  EXPECT_DOUBLE_EQ(c.mapping.keyframe_dist, d.mapping.keyframe_dist);
  EXPECT_DOUBLE_EQ(c.mapping.keyframe_angle, d.mapping.keyframe_angle);
  EXPECT_DOUBLE_EQ(c.mapping.keyframe_density, d.mapping.keyframe_density);
  EXPECT_DOUBLE_EQ(c.mapping.search_radius, d.mapping.search_radius);
  EXPECT_EQ(c.mapping.max_iterations, d.mapping.max_iterations);
  EXPECT_EQ(c.mapping.window_size, d.mapping.window_size);
  EXPECT_EQ(c.loop.enable, d.loop.enable);
  EXPECT_EQ(c.loop.scan_context, d.loop.scan_context);
  EXPECT_DOUBLE_EQ(c.loop.search_radius, d.loop.search_radius);
  EXPECT_DOUBLE_EQ(c.loop.time_diff, d.loop.time_diff);
  EXPECT_DOUBLE_EQ(c.loop.fitness_score, d.loop.fitness_score);
  EXPECT_EQ(c.gps.enable, d.gps.enable);
  EXPECT_EQ(c.gps.use_elevation, d.gps.use_elevation);
  EXPECT_DOUBLE_EQ(c.gps.cov_threshold, d.gps.cov_threshold);
  EXPECT_DOUBLE_EQ(c.gps.pose_cov_threshold, d.gps.pose_cov_threshold);
  EXPECT_DOUBLE_EQ(c.output.map_leaf, d.output.map_leaf);
}

TEST(Config, LioSamExtrinsicMapsOntoTImuLidar) {
  // extrinsicRot rotates IMU vectors into the lidar frame; extrinsicTrans is the IMU origin
  // in lidar-aligned axes. A lidar point at the IMU origin must land at the IMU origin.
  const Config c = parseConfig(
      "lio_sam:\n  extrinsicRot: [0, -1, 0, 1, 0, 0, 0, 0, 1]\n  extrinsicTrans: [0.1, 0.2, 0.3]\n",
      "t.yaml");
  Mat3 R_lidar_imu;
  R_lidar_imu << 0, -1, 0, 1, 0, 0, 0, 0, 1;
  EXPECT_TRUE(c.extrinsic.T_imu_lidar.linear().isApprox(R_lidar_imu.transpose()));
  const Vec3 imu_origin_in_lidar(0.1, 0.2, 0.3);
  EXPECT_LT((c.extrinsic.T_imu_lidar * imu_origin_in_lidar).norm(), 1e-12);
  // extrinsicRPY defaults to extrinsicRot: no orientation correction.
  EXPECT_TRUE(c.extrinsic.R_orientation_correction.isApprox(Mat3::Identity()));
}

TEST(Config, OwnExtrinsicKeyWinsAndWarnsWhenBothGiven) {
  std::vector<std::string> warnings;
  const Config c = parseConfig(
      "lio_sam:\n  extrinsicRot: [-1, 0, 0, 0, 1, 0, 0, 0, -1]\n"
      "  T_imu_lidar: {rotation: [1,0,0, 0,1,0, 0,0,1], translation: [0.5, 0, -0.1]}\n",
      "t.yaml", &warnings);
  EXPECT_TRUE(c.extrinsic.T_imu_lidar.translation().isApprox(Vec3(0.5, 0, -0.1)));
  EXPECT_TRUE(c.extrinsic.T_imu_lidar.linear().isApprox(Mat3::Identity()));
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("T_imu_lidar"), std::string::npos);
}

TEST(Config, UnknownKeyIsNamedInAWarning) {
  std::vector<std::string> warnings;
  parseConfig(withKey("imuAccNoize: 0.1"), "t.yaml", &warnings);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("lio_sam/imuAccNoize"), std::string::npos);
}

TEST(Config, BadValuesNameTheKey) {
  expectError(withKey("N_SCAN: 0"), "lio_sam/N_SCAN");
  expectError(withKey("N_SCAN: sixteen"), "lio_sam/N_SCAN': must be an integer");
  expectError(withKey("imuAccNoise: -0.1"), "lio_sam/imuAccNoise': must be >= 0");
  expectError(withKey("imuGravity: [1, 2]"), "lio_sam/imuGravity': must be a number");
  expectError(withKey("extrinsicRot: [1, 0, 0, 0, 2, 0, 0, 0, 1]"), "not a rotation matrix");
  expectError(withKey("extrinsicRot: [-1, 0, 0, 0, -1, 0, 0, 0, -1]"), "not a rotation matrix");
  expectError(withKey("extrinsicTrans: [0, 0]"), "list of 3 numbers");
  expectError(withKey("sensor: kinect"), "unknown sensor 'kinect'");
  expectError(withKey("loopClosureEnableFlag: maybe"), "true or false");
  expectError("lio_sam: [1, 2", "not valid YAML");
  expectError(withKey("lidarMinRange: 5\n  lidarMaxRange: 2"), "must exceed lidarMinRange");
}

TEST(Config, ZeroNoiseFallsBackToTheDefaultWithAWarning) {
  std::vector<std::string> warnings;
  const Config c = parseConfig(withKey("imuGyrBiasN: 0"), "t.yaml", &warnings);
  EXPECT_DOUBLE_EQ(c.imu.gyr_bias_noise, ImuConfig{}.gyr_bias_noise);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("imuGyrBiasN"), std::string::npos);
}

TEST(Config, MissingFileIsAnError) {
  EXPECT_THROW(loadConfig("/nonexistent/params.yaml"), ConfigError);
}

}  // namespace
}  // namespace liosam
