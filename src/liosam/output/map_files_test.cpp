#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "liosam/output/g2o_file.hpp"
#include "liosam/output/json_file.hpp"
#include "liosam/output/pcd_file.hpp"

namespace liosam {
namespace {

std::string tempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() / name).string();
}

TEST(PcdFile, BinaryRoundTripAndHeader) {
  const std::string path = tempPath("liosam_map_test.pcd");
  std::vector<MapPoint> points = {{1.f, 2.f, 3.f, 4.f}, {-1.5f, 0.25f, 1e3f, 0.f}};
  writePcd(path, points);
  const auto back = readPcd(path);
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[1].x, -1.5f);
  EXPECT_EQ(back[1].z, 1e3f);
  std::ifstream in(path);
  std::string first, second;
  std::getline(in, first);
  std::getline(in, second);
  EXPECT_EQ(second, "VERSION 0.7");
  EXPECT_FALSE(std::filesystem::exists(path + ".part"));
}

TEST(PcdFile, TruncatedFileIsRejected) {
  const std::string path = tempPath("liosam_map_trunc.pcd");
  writePcd(path, std::vector<MapPoint>(100));
  std::filesystem::resize_file(path, std::filesystem::file_size(path) - 10);
  EXPECT_THROW(readPcd(path), std::runtime_error);
  std::ofstream(path) << "hello\n";
  EXPECT_THROW(readPcd(path), std::runtime_error);
}

TEST(G2oFile, WritesVerticesAndEdgesWithUpperTriangularInformation) {
  PoseGraphExport g;
  g.vertices.resize(2, Pose::Identity());
  g.vertices[1].translation() = Vec3(1, 0, 0);
  GraphEdge e;
  e.from = 0;
  e.to = 1;
  e.relative.translation() = Vec3(1, 0, 0);
  e.information *= 100.0;
  g.edges.push_back(e);
  const std::string path = tempPath("liosam_graph.g2o");
  writeG2o(path, g);
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "VERTEX_SE3:QUAT 0 0 0 0 0 0 0 1");
  std::getline(in, line);
  std::getline(in, line);
  std::istringstream ss(line);
  std::string tag;
  int from, to;
  ss >> tag >> from >> to;
  EXPECT_EQ(tag, "EDGE_SE3:QUAT");
  std::vector<double> rest;
  double x;
  while (ss >> x) rest.push_back(x);
  ASSERT_EQ(rest.size(), 7u + 21u);
  EXPECT_DOUBLE_EQ(rest[7], 100.0);   // (0,0)
  EXPECT_DOUBLE_EQ(rest[8], 0.0);     // (0,1)
  EXPECT_DOUBLE_EQ(rest[13], 100.0);  // (1,1)
}

TEST(G2oFile, ReadsBackWhatItWrote) {
  PoseGraphExport g;
  g.vertices.resize(3, Pose::Identity());
  g.vertices[2].translation() = Vec3(2, -1, 0.5);
  g.vertices[2].linear() = Eigen::AngleAxisd(0.3, Vec3(0, 0, 1)).toRotationMatrix();
  GraphEdge e;
  e.from = 0;
  e.to = 2;
  e.relative = g.vertices[2];
  e.information(0, 3) = e.information(3, 0) = 0.25;
  g.edges.push_back(e);
  const std::string path = tempPath("liosam_graph_roundtrip.g2o");
  writeG2o(path, g);
  const PoseGraphExport back = readG2o(path);
  ASSERT_EQ(back.vertices.size(), 3u);
  ASSERT_EQ(back.edges.size(), 1u);
  EXPECT_TRUE(back.vertices[2].isApprox(g.vertices[2], 1e-8));
  EXPECT_EQ(back.edges[0].to, 2);
  EXPECT_TRUE(back.edges[0].relative.isApprox(e.relative, 1e-8));
  EXPECT_TRUE(back.edges[0].information.isApprox(e.information));
  std::ofstream(path, std::ios::app) << "EDGE_SE3:QUAT 0 1 0 0\n";
  EXPECT_THROW(readG2o(path), std::runtime_error);
}

TEST(JsonFile, WritesAtomically) {
  const std::string path = tempPath("liosam_summary.json");
  writeJson(path, {{"scans", 12}, {"rtf", 25.5}});
  std::ifstream in(path);
  const auto doc = nlohmann::json::parse(in);
  EXPECT_EQ(doc["scans"], 12);
  EXPECT_FALSE(std::filesystem::exists(path + ".part"));
}

}  // namespace
}  // namespace liosam
