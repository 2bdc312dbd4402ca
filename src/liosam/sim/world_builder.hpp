#pragma once
// Procedural world around a path: buildings of varied size and orientation, garden walls,
// poles, trees (trunk + foliage crown), parked cars along the way, and an optional corridor
// (two long plain walls and a ceiling over flat ground: degenerate geometry). Objects keep
// `clearance` metres away from the path so the platform never drives through them.
#include <cstdint>
#include <optional>
#include <vector>

#include "liosam/sim/path.hpp"
#include "liosam/sim/world.hpp"

namespace liosam::sim {

/// A straight corridor: centre line from `start` along `heading`.
struct CorridorSpec {
  Vec2 start = Vec2::Zero();
  double heading = 0.0;
  double length = 150.0;
  double half_width = 2.0;
  double height = 3.0;     // ceiling above the floor
  double floor_z = 0.0;
};

struct WorldParams {
  double clearance = 3.0;        // m, free half-width around the path
  double band = 40.0;            // m beyond the clearance where objects are placed
  // Objects per km of path.
  double buildings = 20.0;
  double walls = 15.0;
  double poles = 30.0;
  double trees = 40.0;
  double cars = 15.0;
  std::optional<CorridorSpec> corridor;
};

/// The flat floor a corridor needs; add it to the terrain before sampling the trajectory.
FlatZone corridorFloor(const CorridorSpec& corridor);

/// Places the objects; `path_xy` samples the path (about 1 m apart) with its heading.
World buildWorld(const WorldParams& params, Terrain terrain, const std::vector<PathState>& path,
                 std::uint64_t seed);

}  // namespace liosam::sim
