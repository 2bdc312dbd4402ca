#pragma once
// The pose graph in g2o's terms (output/g2o_file.hpp), for graph.g2o:
//  - vertices 0..N-1: the keyframe poses T_world_imu;
//  - odometry and loop factors: EDGE_SE3:QUAT with their measurement and information
//    (translation then rotation, as g2o orders them; our error takes the translation in the
//    first frame and the rotation in the second, g2o's both in the second: equal for the
//    small rotations between keyframes, close enough for viewing and re-optimizing);
//  - with GPS factors, vertex N is the ENU frame (T_map_enu) and each GPS factor an edge
//    N -> keyframe whose translation is the fix (ENU), whose rotation is the current
//    estimate, and whose information has the fix's inverse covariance in the translation
//    block (rotated into the edge frame, where g2o measures the translation error; the z
//    row is zero without elevation) and zeros for the rotation: a position-only edge.
#include "liosam/graph/pose_graph.hpp"
#include "liosam/output/g2o_file.hpp"

namespace liosam::graph {

PoseGraphExport exportPoseGraph(const PoseGraph& graph);

}  // namespace liosam::graph
