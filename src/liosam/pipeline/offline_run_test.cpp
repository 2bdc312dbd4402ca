// End to end on a simulated recording: `liosam run` must be accurate and deterministic (also
// against the same run without its read-ahead thread), and
// loop closures must remove the odometry's drift (paper Table II: LIO-odom vs LIO-SAM).
#include "liosam/pipeline/offline_run.hpp"

#include <algorithm>
#include <filesystem>

#include <unistd.h>

#include <gtest/gtest.h>

#include "liosam/eval/evaluate.hpp"
#include "liosam/eval/loop_check.hpp"
#include "liosam/io/bag_reader.hpp"
#include "liosam/output/g2o_file.hpp"
#include "liosam/output/keyframe_cloud_file.hpp"
#include "liosam/output/trajectory_file.hpp"
#include "liosam/pipeline/lio_sam_system.hpp"
#include "liosam/pipeline/recording_run.hpp"
#include "liosam/sim/recording.hpp"
#include "liosam/sim/scenario.hpp"

namespace liosam::pipeline {
namespace {

/// The online trajectory (each scan's estimate at its stamp) of the recording read,
/// prepared and processed on this thread, without runBag's read-ahead.
Trajectory runInline(const std::string& bag_path, const std::string& params) {
  Config config = loadConfig(params);
  config.gps.enable = false;
  config.loop.enable = false;
  io::BagReader bag(bag_path);
  bag.selectTopics({config.topics.point_cloud, config.topics.imu});
  LioSamSystem lio(config);
  Trajectory online;
  const auto collect = [&](const std::vector<odometry::ScanResult>& results) {
    for (const auto& r : results) online.push_back({r.stamp, r.T_world_imu_at_stamp});
  };
  while (auto message = bag.next()) {
    if (const auto* imu = std::get_if<ImuSample>(&message->data)) lio.addImu(*imu);
    if (const auto* scan = std::get_if<LidarScan>(&message->data)) lio.addScan(*scan);
    collect(lio.process());
  }
  collect(lio.process(/*flush=*/true));
  return online;
}

class OfflineRunTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // One folder per test process: ctest runs this binary's tests in parallel processes.
    dir_ = (std::filesystem::temp_directory_path() /
            ("liosam_offline_run_test_" + std::to_string(::getpid()))).string();
    std::filesystem::remove_all(dir_);
    // Campus scaled to a 75 m loop (58 s, 578 scans) that ends where it started.
    sim::ScenarioOptions options;
    options.name = "campus";
    options.scale = 0.06;
    bag_ = sim::simulateToDirectory(sim::makeScenario(options), dir_ + "/sim").bag_path;
  }
  static void TearDownTestSuite() { std::filesystem::remove_all(dir_); }
  /// LIO-odom (GPS and loops off) unless `loops`; `recent_map`: the odometry's local map
  /// holds only the most recent keyframes (no spatial sub-keyframes); the first
  /// `max_duration` s (0: all).
  static nlohmann::json run(const std::string& out, bool loops = false, bool recent_map = false,
                            double max_duration = 0.0) {
    return test::runRecording(
        dir_, bag_, out,
        [&](Config& c) {
          c.gps.enable = false;
          c.loop.enable = loops;
          if (recent_map) c.mapping.search_radius = 0.0;
        },
        max_duration);
  }
  static eval::Result evaluate(const std::string& out) { return test::evaluateRun(dir_, out); }
  static std::string dir_, bag_;
};
std::string OfflineRunTest::dir_;
std::string OfflineRunTest::bag_;

TEST_F(OfflineRunTest, ShortCampusIsAccurateAndTheSameEveryTime) {
  const nlohmann::json first = run("run1");
  const nlohmann::json second = run("run2");
  EXPECT_EQ(first["odometry"]["reinitializations"], 0);
  EXPECT_EQ(first["odometry"]["imu_only"], 0);
  EXPECT_GT(first["scans"].get<int>(), 550);
  EXPECT_EQ(first["graph"]["loops"]["added"], 0);

  // Determinism: byte-identical trajectories and keyframes.
  const std::string a = test::readFile(dir_ + "/run1/trajectory.tum");
  ASSERT_FALSE(a.empty());
  EXPECT_EQ(a, test::readFile(dir_ + "/run2/trajectory.tum"));
  EXPECT_EQ(test::readFile(dir_ + "/run1/keyframes.tum"), test::readFile(dir_ + "/run2/keyframes.tum"));
  // runBag prepares the scans ahead on its reading thread; the same as doing it in line.
  const Trajectory online = runInline(bag_, dir_ + "/sim/params.yaml");
  ASSERT_GT(online.size(), 550u);
  writeTrajectory(dir_ + "/inline_online.tum", online, TrajectoryFormat::Tum);
  EXPECT_EQ(test::readFile(dir_ + "/inline_online.tum"),
            test::readFile(dir_ + "/run1/trajectory_online.tum"));

  // Accuracy against ground truth. Measured on this recording: ATE 0.068 m, end-to-end
  // 0.23 m (0.3 % of 75 m) with the lidar factor at 0.01 x the registration information;
  // ATE 0.0060 m, end-to-end 0.019 m since it weighs residuals at 2 cm; ATE 0.0034 m,
  // end-to-end 0.0071 m (0.01 %) since the local map has the keyframes within 50 m (the
  // bounds fail without them).
  const eval::Result r = evaluate("run1");
  EXPECT_LT(r.ate_translation.rmse, 0.008);
  EXPECT_LT(r.end_to_end, 0.014);
  EXPECT_GT(r.path_length, 70.0);

  // Outputs the issue asks for exist and are readable.
  for (const char* f : {"trajectory_kitti.txt", "trajectory_lidar.tum", "keyframes.tum",
                        "map_edges.pcd", "map_planes.pcd", "map_cloud.pcd", "graph.g2o",
                        "summary.json", "keyframe_clouds.bin"})
    EXPECT_TRUE(std::filesystem::exists(dir_ + "/run1/" + f)) << f;
  EXPECT_EQ(test::readFile(dir_ + "/run1/map_cloud.pcd"), test::readFile(dir_ + "/run2/map_cloud.pcd"));

  // Every keyframe's full cloud went to disk as it was made, in order, at its time.
  const Trajectory keyframes = readTrajectory(dir_ + "/run1/keyframes.tum");
  ASSERT_EQ(keyframes.size(), first["odometry"]["keyframes"].get<std::size_t>());
  KeyframeCloudReader clouds(dir_ + "/run1/keyframe_clouds.bin");
  KeyframeCloud record;
  std::size_t records = 0;
  while (clouds.next(&record)) {
    ASSERT_LT(records, keyframes.size());
    EXPECT_EQ(record.id, static_cast<int>(records));
    EXPECT_NEAR(record.t, keyframes[records].t, 1e-6);
    EXPECT_GT(record.points.size(), 1000u);
    ++records;
  }
  EXPECT_FALSE(clouds.damaged());
  EXPECT_EQ(records, keyframes.size());
}

TEST_F(OfflineRunTest, ADurationCutProcessesOnlyTheScansItsImuCovers) {
  // The scans still waiting for IMU at the cut are dropped, not predicted from the last
  // sample held over their sweep: the cut run is the whole run's beginning, byte for byte.
  run("whole");
  run("cut", /*loops=*/false, /*recent_map=*/false, /*max_duration=*/30.0);  // while moving
  const std::string whole = test::readFile(dir_ + "/whole/trajectory_online.tum");
  const std::string cut = test::readFile(dir_ + "/cut/trajectory_online.tum");
  ASSERT_GT(std::count(cut.begin(), cut.end(), '\n'), 280);
  EXPECT_EQ(cut, whole.substr(0, cut.size()));
}

TEST_F(OfflineRunTest, LoopClosuresRemoveTheDriftOfTheOdometry) {
  // With loop closure on, the odometry maps the 25 most recent keyframes only (loops
  // reconnect older places; registration/sub_keyframes.cpp). LIO-odom alone also maps the
  // keyframes within 50 m, which on this 75 m loop already registers the last scans to the
  // first keyframes (end-to-end 0.007 m): the odometry compared here maps the recent ones.
  run("recent", /*loops=*/false, /*recent_map=*/true);
  const nlohmann::json summary = run("loops", /*loops=*/true);
  const eval::Result odom = evaluate("recent");
  const eval::Result sam = evaluate("loops");
  EXPECT_GE(summary["graph"]["loops"]["added"].get<int>(), 1);
  // Measured: end-to-end 0.019 m without loops, 0.0017 m with (11x); ATE 0.0060 -> 0.0019 m
  // (15 loops). The odometry drifts less than the graph's 2 cm correction threshold here, so
  // no correction is reported and the odometry keeps its map (the determinism test and
  // loop_closure_test exercise corrections).
  EXPECT_LT(sam.end_to_end * 5.0, odom.end_to_end);
  EXPECT_LT(sam.end_to_end, 0.006);
  EXPECT_LT(sam.ate_translation.rmse, odom.ate_translation.rmse);

  // No wrong loop (issue #7: relative pose off by > 0.5 m or 2 deg from the truth).
  std::vector<double> times;
  for (const StampedPose& kf : readTrajectory(dir_ + "/loops/keyframes.tum")) times.push_back(kf.t);
  const eval::LoopCheck loops = eval::checkLoops(readTrajectory(dir_ + "/sim/groundtruth.tum"),
                                                 times, readG2o(dir_ + "/loops/graph.g2o"));
  EXPECT_EQ(loops.loops, summary["graph"]["loops"]["added"].get<int>());
  EXPECT_EQ(loops.wrong, 0) << "worst " << loops.worst_translation << " m, " << loops.worst_rotation << " deg";

  // The online trajectory is what was estimated at the time; the corrected one differs.
  EXPECT_NE(test::readFile(dir_ + "/loops/trajectory.tum"), test::readFile(dir_ + "/loops/trajectory_online.tum"));
  EXPECT_EQ(readTrajectory(dir_ + "/loops/trajectory.tum").size(),
            readTrajectory(dir_ + "/loops/trajectory_online.tum").size());
}

}  // namespace
}  // namespace liosam::pipeline
