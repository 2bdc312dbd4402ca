#pragma once
// The elevation angles of a spinning lidar's beams, for clouds that come without a `ring`
// field. Ring convention: ring 0 is the LOWEST beam, indices grow upwards (Velodyne's).
// Elevation of a point = atan2(z, hypot(x, y)) in the lidar frame, radians.
#include <optional>
#include <vector>

#include "liosam/core/config.hpp"
#include "liosam/core/types.hpp"

namespace liosam::frontend {

struct BeamTable {
  std::vector<double> elevations;  // radians, strictly ascending; ring r <-> elevations[r]
};

/// Elevation in single precision (~1e-7 rad, far below any beam spacing).
double elevationOf(const LidarPoint& p);

/// The published beam layout of a sensor, when it is unambiguous from type and beam count:
/// Velodyne with 16 beams = VLP-16, -15 deg .. +15 deg every 2 deg. Otherwise nullopt.
std::optional<BeamTable> knownBeamTable(LidarType type, int n_scan);

/// Derives the beams from the elevation angles of one scan (radians, any order): the
/// sorted angles are cut at their k largest gaps (k < n_scan), k chosen where the ratio of
/// the k-th to the (k+1)-th largest gap peaks (it must be >= 3: boundaries between beams
/// stand out from the gaps inside a beam); tiny clusters (< 1 % of an average beam) are
/// stray points and ignored; each beam's angle is the median of its cluster. Returns at
/// most n_scan beams, fewer when fewer are visible (e.g. upper beams seeing only sky);
/// nullopt when the angles show no clear beam structure.
std::optional<BeamTable> beamTableFromElevations(std::vector<double> elevations, int n_scan);

/// Index of the beam nearest to `elevation` (table must be non-empty).
int nearestBeam(const BeamTable& table, double elevation);

}  // namespace liosam::frontend
