// LIO-GPS end to end (paper Table II, LIO-odom vs LIO-GPS): a 30 s simulated drive (about
// 400 m at up to 15 m/s, GPS sigma 1 m with a 30 s correlated part, one outage) run by
// `liosam run`'s runBag with GPS off and on. GPS must remove most of the odometry's drift,
// and none of the good fixes may be rejected by the innovation gate. Cost: about 37 s to
// simulate and 2 x 7 s to run, on one core.
#include <filesystem>
#include <string>

#include <unistd.h>

#include <gtest/gtest.h>

#include "liosam/pipeline/offline_run.hpp"
#include "liosam/pipeline/recording_run.hpp"
#include "liosam/sim/recording.hpp"
#include "liosam/sim/scenario.hpp"

namespace liosam::pipeline {
namespace {

class GpsRunTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = (std::filesystem::temp_directory_path() /
            ("liosam_gps_run_test_" + std::to_string(::getpid()))).string();
    std::filesystem::remove_all(dir_);
    sim::ScenarioOptions options;
    options.name = "drive";
    options.duration = 30.0;
    bag_ = sim::simulateToDirectory(sim::makeScenario(options), dir_ + "/sim").bag_path;
  }
  static void TearDownTestSuite() { std::filesystem::remove_all(dir_); }
  static nlohmann::json run(const std::string& out, bool gps) {
    return test::runRecording(dir_, bag_, out, [&](Config& c) {
      c.gps.enable = gps;
      c.loop.enable = false;
    });
  }
  static eval::Result evaluate(const std::string& out) { return test::evaluateRun(dir_, out); }
  static std::string dir_, bag_;
};
std::string GpsRunTest::dir_;
std::string GpsRunTest::bag_;

TEST_F(GpsRunTest, GpsRemovesMostOfTheOdometryDriftOnAShortDrive) {
  run("odom", false);
  const nlohmann::json summary = run("gps", true);
  const eval::Result odom = evaluate("odom");
  const eval::Result gps = evaluate("gps");
  const nlohmann::json& counters = summary["graph"]["gps"];
  // Measured: LIO-odom ATE 0.243 m, end-to-end 2.08 m; LIO-GPS ATE 0.162 m, end-to-end
  // 1.00 m (the GPS noise: sigma 1 m) with 8 GPS factors, no fix rejected by the gate.
  ASSERT_GT(odom.end_to_end, 1.5);  // drift for the GPS to remove
  EXPECT_LT(gps.end_to_end, 0.7 * odom.end_to_end);
  EXPECT_LT(gps.end_to_end, 1.5);
  EXPECT_LT(gps.ate_translation.rmse, odom.ate_translation.rmse);
  EXPECT_GE(counters["added"].get<int>(), 4);
  EXPECT_EQ(counters["rejected_by_reason"]["disagrees with estimate"].get<int>(), 0);
  EXPECT_EQ(counters["pending_alignment"].get<int>(), 0);
}

}  // namespace
}  // namespace liosam::pipeline
