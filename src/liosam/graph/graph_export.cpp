#include "liosam/graph/graph_export.hpp"

#include <Eigen/LU>

namespace liosam::graph {

PoseGraphExport exportPoseGraph(const PoseGraph& graph) {
  PoseGraphExport out;
  out.vertices = graph.poses();
  for (const PoseEdge& e : graph.edges()) out.edges.push_back({e.from, e.to, e.T_from_to, e.information});
  if (!graph.hasGpsAlignment()) return out;
  const Pose T_map_enu = graph.gpsAlignment().T_map_enu();
  const int enu_vertex = static_cast<int>(out.vertices.size());
  out.vertices.push_back(T_map_enu);
  const int rows = graph.params().use_gps_elevation ? 3 : 2;
  for (const GpsMeasurement& g : graph.gpsMeasurements()) {
    Pose T_enu_node = T_map_enu.inverse() * graph.pose(g.node);
    T_enu_node.translation() = g.p_enu;
    Mat3 info_enu = Mat3::Zero();
    info_enu.topLeftCorner(rows, rows) = g.covariance.topLeftCorner(rows, rows).inverse();
    Matrix6d info = Matrix6d::Zero();
    const Mat3 R = T_enu_node.linear();
    info.topLeftCorner<3, 3>() = R.transpose() * info_enu * R;
    out.edges.push_back({enu_vertex, g.node, T_enu_node, info});
  }
  return out;
}

}  // namespace liosam::graph
