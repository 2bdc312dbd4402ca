// LIO-GPS end to end (paper Table II, LIO-odom vs LIO-GPS): a 30 s simulated drive (about
// 400 m at up to 15 m/s, GPS sigma 1 m with a 30 s correlated part, one outage) run by
// `liosam run`'s runBag with GPS off and on. The odometry drifts 0.2 m there, far less than
// the GPS noise: GPS must align its frame to the map and must not pull its noise into the
// trajectory, and none of the good fixes may be rejected by the innovation gate. (With the
// odometry of before fe5de5d, 2.1 m of drift, this test checked that GPS removed most of it;
// full-length figures of that kind are in the bench table.) Cost: about 37 s to simulate and
// 2 x 7 s to run, on one core.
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

TEST_F(GpsRunTest, GpsOnAnAccurateShortDriveAlignsItsFrameAndAddsNoNoise) {
  run("odom", false);
  const nlohmann::json summary = run("gps", true);
  const eval::Result odom = evaluate("odom");
  const eval::Result gps = evaluate("gps");
  const nlohmann::json& counters = summary["graph"]["gps"];
  // Measured: LIO-odom ATE 0.0621 m, end-to-end 0.199 m; LIO-GPS ATE 0.0623 m, end-to-end
  // 0.201 m with 6 GPS factors (the frame alignment), no fix rejected by the gate. Before the
  // graph's calibration (2c6ea85) GPS made campus worse than LIO-odom by 0.45 m end to end.
  ASSERT_LT(odom.end_to_end, 0.5);  // the case covered: odometry better than the GPS
  EXPECT_LT(gps.end_to_end, odom.end_to_end + 0.05);
  EXPECT_LT(gps.ate_translation.rmse, odom.ate_translation.rmse + 0.02);
  EXPECT_GE(counters["added"].get<int>(), 4);
  EXPECT_EQ(counters["rejected_by_reason"]["disagrees with estimate"].get<int>(), 0);
  EXPECT_EQ(counters["pending_alignment"].get<int>(), 0);
}

}  // namespace
}  // namespace liosam::pipeline
