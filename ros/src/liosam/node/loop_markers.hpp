#pragma once
// lio_sam/mapping/loop_closure_constraints as LIO-SAM draws it (visualizeLoopClosure): one
// SPHERE_LIST of the keyframes joined by loop factors (ns loop_nodes) and one LINE_LIST with a
// segment per loop factor (ns loop_edges), at the keyframes' current graph positions.
#include <string>
#include <vector>

#include <visualization_msgs/MarkerArray.h>

#include "liosam/graph/pose_graph.hpp"

namespace liosam::node {

/// The loop factors among `edges`, drawn between `poses` (T_world_imu by node index) in
/// `frame` at time `t` (a loop whose nodes have no pose yet is left out). Markers without
/// points when there is no loop yet.
visualization_msgs::MarkerArray loopMarkers(const std::vector<graph::PoseEdge>& edges,
                                            const std::vector<Pose>& poses, double t,
                                            const std::string& frame);

}  // namespace liosam::node
