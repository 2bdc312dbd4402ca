#pragma once
// The keyframe pose graph in g2o's text format (VERTEX_SE3:QUAT / EDGE_SE3:QUAT), as read by
// g2o_viewer and most pose-graph tools. Edge information is in g2o's order [t, rotation].
#include <string>
#include <vector>

#include <Eigen/Core>

#include "liosam/core/types.hpp"

namespace liosam {

struct GraphEdge {
  int from = 0, to = 0;
  Pose relative = Pose::Identity();  // T_from_to
  Eigen::Matrix<double, 6, 6> information = Eigen::Matrix<double, 6, 6>::Identity();
};

struct PoseGraphExport {
  std::vector<Pose> vertices;  // index = vertex id
  std::vector<GraphEdge> edges;
};

/// Writes the graph atomically (temporary file, then rename).
void writeG2o(const std::string& path, const PoseGraphExport& graph);

/// Reads VERTEX_SE3:QUAT and EDGE_SE3:QUAT lines (others are skipped); throws
/// std::runtime_error naming the file and line when one of them is malformed.
PoseGraphExport readG2o(const std::string& path);

}  // namespace liosam
