#pragma once
// save_map: the keyframe maps written into a folder the user names, without ever deleting or
// replacing a file (LIO-SAM's save_map ran `rm -r` on the folder it was given).
//
// Files (the names `liosam run` uses, world frame, voxel leaf = resolution):
//   map_cloud.pcd, map_edges.pcd, map_planes.pcd   binary PCD (x y z intensity)
//   keyframes.tum                                  keyframe IMU poses
// When any of these names (or the temporary "<name>.part" a writer uses) already exists in
// the folder, the whole set gets the first free suffix: map_cloud_1.pcd, ..., keyframes_1.tum.
#include <cstddef>
#include <string>
#include <vector>

#include "liosam/node/keyframe_store.hpp"

namespace liosam::node {

struct SavedMap {
  std::vector<std::string> files;  // paths written
  std::size_t cloud_points = 0;    // points in map_cloud
};

/// Writes the set into `folder`, creating it (with its parents) when missing; `resolution`
/// <= 0 keeps every point. Throws std::runtime_error with a one-line message naming the
/// folder or file: no keyframes, folder not creatable or not a folder, write failure.
SavedMap saveMap(const KeyframeSnapshot& keyframes, const std::string& folder, double resolution);

}  // namespace liosam::node
