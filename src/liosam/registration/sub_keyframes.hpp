#pragma once
// Which keyframes make the local map (LIO-SAM's "surrounding keyframes", paper Sec. III-C):
// the n most recent ones, and the keyframes within the search radius of the newest one,
// thinned to one per cell of a world-anchored grid of the keyframe density (the original:
// key poses within 50 m downsampled at 2 m, plus the last 10 s). Without the spatial part a
// sensor that turns on the spot or comes back forgets the map it started in after n
// keyframes and drifts against its own recent keyframes. Measured, full simulated
// scenarios, LIO-odom, ATE / end-to-end (m), 25 most recent -> with the spatial part:
// rotation (402 keyframes within 1 m) 0.029 / 0.098 -> 0.0068 / 0.022, campus 0.079 /
// 0.279 -> 0.069 / 0.061, drive 0.324 / 0.877 -> 0.210 / 0.164, walking 0.085 / 0.204 ->
// 0.072 / 0.129; park (no revisit within 50 m before its end) 3.2 / 10.0 -> 7.5 / 23.8.
//
// A cell is represented by its oldest keyframe: the representative never changes, so the
// map does not churn, and it is the keyframe the cell was mapped from first.
#include <vector>

#include <Eigen/Core>

#include "liosam/core/config.hpp"
#include "liosam/registration/voxel_hash_table.hpp"

namespace liosam::registration {

struct SubKeyframeParams {
  int recent = 25;         // MappingConfig::sub_keyframes
  double density = 2.0;    // m, MappingConfig::keyframe_density
  double radius = 50.0;    // m, MappingConfig::search_radius; 0: only the recent ones
};

/// From the configuration; the spatial part only when loop closure is off (see the .cpp).
SubKeyframeParams subKeyframeParamsFrom(const Config& config);

class SubKeyframeIndex {
 public:
  /// Throws std::invalid_argument unless recent >= 1, density > 0 and radius >= 0.
  explicit SubKeyframeIndex(const SubKeyframeParams& params = {});

  /// Keyframe `id` at `position` (world); ids must come in increasing order.
  void add(int id, const Eigen::Vector3d& position);
  /// Forgets every keyframe (e.g. before re-adding them at corrected poses).
  void clear();

  /// Ids, ascending, of the local map's keyframes when the newest keyframe is at `position`.
  std::vector<int> around(const Eigen::Vector3d& position) const;

 private:
  SubKeyframeParams params_;
  VoxelHashTable cell_;                 // density cell -> index into the representatives
  std::vector<int> representative_ids_;
  std::vector<Eigen::Vector3d> representative_positions_;
  std::vector<int> ids_;                // every keyframe, in order of addition
};

}  // namespace liosam::registration
