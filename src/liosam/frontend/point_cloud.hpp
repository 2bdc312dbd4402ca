#pragma once
// The point container the front end hands to the rest of the pipeline: xyz in float,
// one frame for the whole cloud (stated wherever a cloud is produced).
#include <vector>

#include <Eigen/Core>

namespace liosam::frontend {

using PointCloud = std::vector<Eigen::Vector3f>;

}  // namespace liosam::frontend
