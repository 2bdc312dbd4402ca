// Wrong configurations for the 25 s simulated campus walk, end to end (see
// robustness_imu_test.cpp for what every case checks; right config: ATE 0.036 m).
#include <fstream>
#include <regex>
#include <sstream>

#include <gtest/gtest.h>

#include "robustness_fixture.hpp"

namespace liosam::faults::test {
namespace {

std::string paramsText() {
  std::ifstream in(campus().params);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

Config campusConfig() { return loadConfig(campus().params); }

CaseResult runConfig(const std::string& name, const Config& config) {
  return runCase(name, campus().bag, config, campus());
}

TEST(ConfigFaults, ZeroNoiseValuesFallBackToTheDefaultsWithAWarning) {
  const std::string text = std::regex_replace(
      paramsText(), std::regex("(imu(AccNoise|GyrNoise|AccBiasN|GyrBiasN)): .*"), "$1: 0");
  std::vector<std::string> warnings;
  const Config config = parseConfig(text, "zero-noise params", &warnings);
  EXPECT_EQ(warnings.size(), 4u);
  EXPECT_DOUBLE_EQ(config.imu.acc_noise, ImuConfig{}.acc_noise);
  // Floored at 1e-6 instead, the run diverged (ATE 3.0 m, end-to-end 22 m).
  const CaseResult r = runConfig("zero_noise", config);
  EXPECT_EQ(nonFiniteOutput(r.out_dir), "");
  EXPECT_LT(r.error.ate_translation.rmse, 0.08);
  EXPECT_LT(r.error.end_to_end, 0.4);
}

TEST(ConfigFaults, WrongImuRateIsMeasuredAndReplaced) {
  for (const double rate : {1000.0, 50.0}) {
    SCOPED_TRACE(rate);
    Config config = campusConfig();
    config.imu.rate = rate;  // the data come at 200 Hz
    const CaseResult r = runConfig("imu_rate", config);
    EXPECT_EQ(nonFiniteOutput(r.out_dir), "");
    EXPECT_TRUE(r.summary["imu"]["rate_mismatch"].get<bool>());
    EXPECT_NEAR(r.summary["imu"]["measured_rate_hz"].get<double>(), 200.0, 1.0);
    EXPECT_EQ(r.summary["imu"]["gaps"], 0);  // not one per sample (1000 Hz)
    // The rate only judges gaps: measured ATE 0.036 m, end-to-end 0.18 m, as fault-free.
    EXPECT_LT(r.error.ate_translation.rmse, 0.08);
    EXPECT_LT(r.error.end_to_end, 0.4);
  }
}

TEST(ConfigFaults, NScanLargerThanTheDataIsHarmless) {
  Config config = campusConfig();
  config.lidar.n_scan = 32;  // the data have 16 beams
  const CaseResult r = runConfig("n_scan_32", config);
  EXPECT_EQ(nonFiniteOutput(r.out_dir), "");
  EXPECT_EQ(r.summary["odometry"]["imu_only"], 0);
  EXPECT_LT(r.error.ate_translation.rmse, 0.08);  // measured 0.036 m, as fault-free
  EXPECT_LT(r.error.end_to_end, 0.4);
}

TEST(ConfigFaults, NScanSmallerThanTheDataStopsTheRunNamingIt) {
  Config config = campusConfig();
  config.lidar.n_scan = 8;  // the data have 16 beams
  // Before: 238 of 239 scans IMU-only (rings >= N_SCAN dropped, no edges), ATE 12.5 m, silent.
  try {
    runConfig("n_scan_8", config);
    FAIL() << "the run did not stop";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("set N_SCAN"), std::string::npos) << e.what();
  }
}

// Wrong by 180 deg about z (the ground still looks level) or about x (the ground is above):
// both diverged silently before the extrinsic check (ATE 5.1 m / 73 m, end-to-end 27 m /
// 295 m, 45 s / 64 s to run). Now the run stops with one error naming the extrinsic keys,
// after writing the outputs and the summary of what it processed. Measured: about z, the
// rotation check at t=4.8 s (2.3 s into the walk, 8 pairs, 31 deg, disagreement 94 %; the
// right extrinsic: 2.3 %); about x, the ground check at the first scan (normal 160 deg from
// up; right: 0.4 deg). Cost: < 1 s, and ~3 s for the right extrinsic.
TEST(ConfigFaults, ExtrinsicWrongBy180DegreesIsDetected) {
  for (const Vec3& axis : {Vec3::UnitZ(), Vec3::UnitX()}) {
    SCOPED_TRACE(axis.transpose());
    Config config = campusConfig();
    config.extrinsic.T_imu_lidar.linear() =
        config.extrinsic.T_imu_lidar.linear() * Eigen::AngleAxisd(M_PI, axis).toRotationMatrix();
    try {
      runConfig("extrinsic_180", config);
      ADD_FAILURE() << "the run finished without noticing the extrinsic";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("extrinsicRot / T_imu_lidar"), std::string::npos) << e.what();
    }
    const std::string dir = caseDir("extrinsic_180");
    const auto summary = nlohmann::json::parse(std::ifstream(dir + "/summary.json"));
    EXPECT_EQ(summary["extrinsic_check"]["mismatches"], 1);
    EXPECT_EQ(summary["extrinsic_check"]["verdict"], "disagrees");
    EXPECT_TRUE(summary.contains("stopped"));
    EXPECT_EQ(nonFiniteOutput(dir), "");
    EXPECT_TRUE(std::ifstream(dir + "/trajectory.tum").good());
  }
}

TEST(ConfigFaults, RightExtrinsicAgreesWithTheData) {
  const CaseResult r = runConfig("extrinsic_right", campusConfig());
  EXPECT_EQ(r.summary["extrinsic_check"]["verdict"], "agrees");
  EXPECT_EQ(r.summary["extrinsic_check"]["mismatches"], 0);
  EXPECT_FALSE(r.summary.contains("stopped"));
}

}  // namespace
}  // namespace liosam::faults::test
