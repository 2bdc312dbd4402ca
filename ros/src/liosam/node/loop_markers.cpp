#include "liosam/node/loop_markers.hpp"

#include "liosam/io/ros_time.hpp"

namespace liosam::node {
namespace {

visualization_msgs::Marker marker(const std::string& ns, int id, int type, double t,
                                  const std::string& frame) {
  visualization_msgs::Marker m;
  m.header.frame_id = frame;
  m.header.stamp = io::toRosTime(t);
  m.ns = ns;
  m.id = id;
  m.type = type;
  m.action = visualization_msgs::Marker::ADD;
  m.pose.orientation.w = 1.0;
  m.color.a = 1.0;
  return m;
}

geometry_msgs::Point point(const Pose& T) {
  geometry_msgs::Point p;
  p.x = T.translation().x();
  p.y = T.translation().y();
  p.z = T.translation().z();
  return p;
}

}  // namespace

visualization_msgs::MarkerArray loopMarkers(const std::vector<graph::PoseEdge>& edges,
                                            const std::vector<Pose>& poses, double t,
                                            const std::string& frame) {
  using visualization_msgs::Marker;
  Marker nodes = marker("loop_nodes", 0, Marker::SPHERE_LIST, t, frame);
  nodes.scale.x = nodes.scale.y = nodes.scale.z = 0.3;
  nodes.color.g = 0.8f;
  nodes.color.b = 1.0f;
  Marker lines = marker("loop_edges", 1, Marker::LINE_LIST, t, frame);
  lines.scale.x = 0.1;
  lines.color.r = lines.color.g = 0.9f;
  const auto size = static_cast<int>(poses.size());
  for (const graph::PoseEdge& e : edges) {
    if (e.kind != graph::EdgeKind::Loop || e.from >= size || e.to >= size) continue;
    for (const int node : {e.to, e.from}) {
      const geometry_msgs::Point p = point(poses[static_cast<std::size_t>(node)]);
      nodes.points.push_back(p);
      lines.points.push_back(p);
    }
  }
  visualization_msgs::MarkerArray out;
  out.markers = {nodes, lines};
  return out;
}

}  // namespace liosam::node
