// End to end on a simulated recording: `liosam run` must be accurate and deterministic.
#include "liosam/pipeline/offline_run.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "liosam/eval/evaluate.hpp"
#include "liosam/output/trajectory_file.hpp"
#include "liosam/sim/recording.hpp"
#include "liosam/sim/scenario.hpp"

namespace liosam::pipeline {
namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

class OfflineRunTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = (std::filesystem::temp_directory_path() / "liosam_offline_run_test").string();
    std::filesystem::remove_all(dir_);
    sim::ScenarioOptions options;
    options.name = "campus";
    options.duration = 25.0;
    bag_ = sim::simulateToDirectory(sim::makeScenario(options), dir_ + "/sim").bag_path;
  }
  static nlohmann::json run(const std::string& out) {
    RunOptions options;
    options.bag = bag_;
    options.out_dir = dir_ + "/" + out;
    options.quiet = true;
    return runBag(loadConfig(dir_ + "/sim/params.yaml"), options);
  }
  static std::string dir_, bag_;
};
std::string OfflineRunTest::dir_;
std::string OfflineRunTest::bag_;

TEST_F(OfflineRunTest, ShortCampusIsAccurateAndTheSameEveryTime) {
  const nlohmann::json first = run("run1");
  const nlohmann::json second = run("run2");
  EXPECT_EQ(first["odometry"]["reinitializations"], 0);
  EXPECT_EQ(first["odometry"]["imu_only"], 0);
  EXPECT_GT(first["scans"].get<int>(), 200);

  // Determinism: byte-identical trajectories and keyframes.
  const std::string a = slurp(dir_ + "/run1/trajectory.tum");
  ASSERT_FALSE(a.empty());
  EXPECT_EQ(a, slurp(dir_ + "/run2/trajectory.tum"));
  EXPECT_EQ(slurp(dir_ + "/run1/keyframes.tum"), slurp(dir_ + "/run2/keyframes.tum"));

  // Accuracy against ground truth. Measured on this recording (25 s, 31 m, its start is
  // degenerate for the first 4 s): ATE 0.035 m, end-to-end 0.18 m; the bounds leave about
  // 2.3x margin.
  const eval::Result r = eval::evaluate(readTrajectory(dir_ + "/sim/groundtruth.tum"),
                                        readTrajectory(dir_ + "/run1/trajectory.tum"));
  EXPECT_LT(r.ate_translation.rmse, 0.08);
  EXPECT_LT(r.end_to_end, 0.4);
  EXPECT_GT(r.path_length, 20.0);

  // Outputs the issue asks for exist and are readable.
  for (const char* f : {"trajectory_kitti.txt", "trajectory_lidar.tum", "keyframes.tum",
                        "map_edges.pcd", "map_planes.pcd", "map_cloud.pcd", "graph.g2o",
                        "summary.json"})
    EXPECT_TRUE(std::filesystem::exists(dir_ + "/run1/" + f)) << f;
}

}  // namespace
}  // namespace liosam::pipeline
