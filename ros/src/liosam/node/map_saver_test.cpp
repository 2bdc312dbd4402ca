#include "liosam/node/map_saver.hpp"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "liosam/node/map_clouds.hpp"
#include "liosam/output/pcd_file.hpp"
#include "liosam/output/trajectory_file.hpp"

namespace liosam::node {
namespace {
namespace fs = std::filesystem;

/// Two keyframes 10 m apart along x, each with one edge, one plane and two cloud points
/// 0.01 m apart (one voxel at 0.1 m).
KeyframeSnapshot twoKeyframes() {
  KeyframeSnapshot kfs;
  for (int i = 0; i < 2; ++i) {
    auto clouds = std::make_shared<KeyframeClouds>();
    clouds->edges = {Eigen::Vector3f(1.f, 0.f, 0.f)};
    clouds->planes = {Eigen::Vector3f(0.f, 2.f, 0.f)};
    clouds->cloud = {Eigen::Vector3f(0.f, 0.f, 1.02f), Eigen::Vector3f(0.f, 0.f, 1.03f)};
    StoredKeyframe kf;
    kf.t = 100.0 + i;
    kf.T_world_imu.translation() = Vec3(10.0 * i, 0.0, 0.0);
    kf.T_world_lidar = kf.T_world_imu;
    kf.T_world_lidar.translation().z() += 0.5;
    kf.clouds = clouds;
    kfs.push_back(kf);
  }
  return kfs;
}

class MapSaverTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("liosam_map_saver_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(MapSaverTest, WritesWorldMapsAndKeyframesIntoANewFolder) {
  const fs::path folder = dir_ / "a" / "b";
  const SavedMap saved = saveMap(twoKeyframes(), folder.string(), 0.1);
  ASSERT_EQ(saved.files.size(), 4u);
  EXPECT_EQ(saved.files[0], (folder / "map_cloud.pcd").string());
  const auto cloud = readPcd((folder / "map_cloud.pcd").string());
  ASSERT_EQ(cloud.size(), 2u);  // one voxel per keyframe at 0.1 m
  EXPECT_EQ(saved.cloud_points, 2u);
  EXPECT_NEAR(cloud[1].x, 10.f, 1e-5);
  EXPECT_NEAR(cloud[1].z, 1.525f, 1e-5);  // lidar 0.5 m above the IMU, centroid of the voxel
  const auto edges = readPcd((folder / "map_edges.pcd").string());
  ASSERT_EQ(edges.size(), 2u);
  EXPECT_NEAR(edges[0].x, 1.f, 1e-6);
  EXPECT_EQ(readPcd((folder / "map_planes.pcd").string()).size(), 2u);
  const Trajectory poses = readTrajectory((folder / "keyframes.tum").string());
  ASSERT_EQ(poses.size(), 2u);
  EXPECT_DOUBLE_EQ(poses[1].pose.translation().x(), 10.0);
  EXPECT_DOUBLE_EQ(poses[1].t, 101.0);
}

TEST_F(MapSaverTest, ResolutionZeroKeepsEveryPoint) {
  saveMap(twoKeyframes(), dir_.string(), 0.0);
  EXPECT_EQ(readPcd((dir_ / "map_cloud.pcd").string()).size(), 4u);
}

TEST_F(MapSaverTest, NeverReplacesOrDeletesExistingFiles) {
  fs::create_directories(dir_);
  { std::ofstream(dir_ / "map_cloud.pcd") << "user data"; }
  { std::ofstream(dir_ / "notes.txt") << "keep me"; }
  { std::ofstream(dir_ / "map_edges_1.pcd.part") << "half-written by someone"; }
  const SavedMap saved = saveMap(twoKeyframes(), dir_.string(), 0.1);
  // _1 is blocked by a temporary of that name, so the set goes to _2.
  EXPECT_EQ(saved.files[0], (dir_ / "map_cloud_2.pcd").string());
  EXPECT_EQ(saved.files[3], (dir_ / "keyframes_2.tum").string());
  for (const auto& f : saved.files) EXPECT_TRUE(fs::exists(f)) << f;
  auto content = [](const fs::path& p) {
    std::ifstream in(p);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  EXPECT_EQ(content(dir_ / "map_cloud.pcd"), "user data");
  EXPECT_EQ(content(dir_ / "notes.txt"), "keep me");
  EXPECT_EQ(content(dir_ / "map_edges_1.pcd.part"), "half-written by someone");
  EXPECT_FALSE(fs::exists(dir_ / "map_edges.pcd"));  // the set is never split across suffixes
  // A second save goes next to it.
  EXPECT_EQ(saveMap(twoKeyframes(), dir_.string(), 0.1).files[0], (dir_ / "map_cloud_3.pcd").string());
}

TEST_F(MapSaverTest, RefusesUnusableRequests) {
  EXPECT_THROW(saveMap({}, dir_.string(), 0.1), std::runtime_error);
  EXPECT_THROW(saveMap(twoKeyframes(), "", 0.1), std::runtime_error);
  fs::create_directories(dir_);
  { std::ofstream(dir_ / "file") << "x"; }
  try {
    saveMap(twoKeyframes(), (dir_ / "file").string(), 0.1);
    FAIL() << "a file is not a folder";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find((dir_ / "file").string()), std::string::npos) << e.what();
  }
  EXPECT_TRUE(fs::is_regular_file(dir_ / "file"));
}

TEST(MapClouds, SelectsLastAndNearbyKeyframes) {
  KeyframeSnapshot kfs;
  for (int i = 0; i < 6; ++i) {
    StoredKeyframe kf;
    kf.T_world_imu.translation() = Vec3(3.0 * i, 0.0, 0.0);  // x = 0, 3, ..., 15
    kf.clouds = std::make_shared<KeyframeClouds>();
    kfs.push_back(kf);
  }
  EXPECT_EQ(lastKeyframes(kfs, 2), (std::vector<std::size_t>{4, 5}));
  EXPECT_EQ(lastKeyframes(kfs, 10).size(), 6u);
  EXPECT_EQ(allKeyframes(kfs).size(), 6u);
  // Within 7 m of x = 15: x = 9, 12, 15.
  EXPECT_EQ(keyframesNear(kfs, 7.0, 0.0), (std::vector<std::size_t>{3, 4, 5}));
  // Cubes of 10 m: x = 9 in [0, 10), 12 and 15 in [10, 20): the first of each.
  EXPECT_EQ(keyframesNear(kfs, 7.0, 10.0), (std::vector<std::size_t>{3, 4}));
  EXPECT_TRUE(keyframesNear({}, 7.0, 10.0).empty());
}

}  // namespace
}  // namespace liosam::node
