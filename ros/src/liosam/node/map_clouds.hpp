#pragma once
// World-frame maps assembled from stored keyframes (for publishing and for save_map).
#include <cstddef>
#include <vector>

#include "liosam/node/keyframe_store.hpp"
#include "liosam/registration/point_cloud.hpp"

namespace liosam::node {

using CloudMember = frontend::PointCloud KeyframeClouds::*;

/// The `member` clouds of `keyframes[indices]` in the world frame, concatenated and
/// voxel-downsampled with `leaf` (no downsampling when leaf <= 0).
registration::PointCloud worldCloud(const KeyframeSnapshot& keyframes,
                                    const std::vector<std::size_t>& indices, CloudMember member,
                                    double leaf);

/// Indices of all keyframes, in order.
std::vector<std::size_t> allKeyframes(const KeyframeSnapshot& keyframes);

/// Indices of the last `n` keyframes (the local map the estimator matches against).
std::vector<std::size_t> lastKeyframes(const KeyframeSnapshot& keyframes, std::size_t n);

/// LIO-SAM's global-map selection: keyframes within `radius` of the newest one, thinned to
/// the first keyframe met in each cube of side `density` (no thinning when density <= 0).
std::vector<std::size_t> keyframesNear(const KeyframeSnapshot& keyframes, double radius,
                                       double density);

}  // namespace liosam::node
