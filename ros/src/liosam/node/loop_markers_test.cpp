#include "liosam/node/loop_markers.hpp"

#include <gtest/gtest.h>

namespace liosam::node {
namespace {

Pose at(double x, double y) {
  Pose T = Pose::Identity();
  T.translation() = Vec3(x, y, 0.5);
  return T;
}

TEST(LoopMarkers, NodesAndOneSegmentPerLoopFactorAsLioSamDrawsThem) {
  const std::vector<Pose> poses = {at(0, 0), at(1, 0), at(2, 0), at(0.2, 0.1)};
  std::vector<graph::PoseEdge> edges;
  for (int i = 0; i < 3; ++i) edges.push_back({graph::EdgeKind::Odometry, i, i + 1, Pose::Identity(), graph::Matrix6d::Identity()});
  edges.push_back({graph::EdgeKind::Loop, 0, 3, Pose::Identity(), graph::Matrix6d::Identity()});
  edges.push_back({graph::EdgeKind::Loop, 1, 7, Pose::Identity(), graph::Matrix6d::Identity()});  // node 7 unknown

  const visualization_msgs::MarkerArray a = loopMarkers(edges, poses, 12.5, "odom");
  ASSERT_EQ(a.markers.size(), 2u);
  const auto& nodes = a.markers[0];
  const auto& lines = a.markers[1];
  EXPECT_EQ(nodes.ns, "loop_nodes");
  EXPECT_EQ(nodes.type, visualization_msgs::Marker::SPHERE_LIST);
  EXPECT_EQ(lines.ns, "loop_edges");
  EXPECT_EQ(lines.type, visualization_msgs::Marker::LINE_LIST);
  EXPECT_EQ(nodes.header.frame_id, "odom");
  EXPECT_DOUBLE_EQ(lines.header.stamp.toSec(), 12.5);
  ASSERT_EQ(lines.points.size(), 2u);  // one segment: query (3) -> match (0)
  EXPECT_DOUBLE_EQ(lines.points[0].x, 0.2);
  EXPECT_DOUBLE_EQ(lines.points[0].y, 0.1);
  EXPECT_DOUBLE_EQ(lines.points[1].x, 0.0);
  EXPECT_DOUBLE_EQ(lines.points[1].z, 0.5);
  EXPECT_EQ(nodes.points.size(), 2u);
  EXPECT_GT(nodes.scale.x, 0.0);
  EXPECT_GT(lines.scale.x, 0.0);
  EXPECT_EQ(nodes.color.a, 1.0f);
}

TEST(LoopMarkers, NoLoopGivesEmptyMarkers) {
  const std::vector<graph::PoseEdge> edges = {{graph::EdgeKind::Odometry, 0, 1, Pose::Identity(), graph::Matrix6d::Identity()}};
  const auto a = loopMarkers(edges, {at(0, 0), at(1, 0)}, 1.0, "odom");
  ASSERT_EQ(a.markers.size(), 2u);
  EXPECT_TRUE(a.markers[0].points.empty());
  EXPECT_TRUE(a.markers[1].points.empty());
}

}  // namespace
}  // namespace liosam::node
