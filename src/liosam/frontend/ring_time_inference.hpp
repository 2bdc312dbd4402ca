#pragma once
// Fills in the `ring` and `time` fields of clouds that arrive without them.
//
// Rings: from the elevation angle and a beam table (see beam_table.hpp; ring 0 = lowest
// beam). The table is derived from the scan itself; when the scan shows fewer than n_scan
// beams and the sensor's layout is known (VLP-16), the published table is used. A scan
// with no beam structure at all gets no rings (the front end then uses ring-free
// features), whatever the configured sensor.
//
// Times (seconds after the scan stamp, which is taken to be the start of the sweep): from
// the azimuth a = atan2(y, x) and the spin. If the points of every ring are in firing
// order (the array order sweeps monotonically in azimuth), spin direction and start
// azimuth are read from that order and each point's angle swept since the start is
// accumulated along its ring. Otherwise (unsorted points) the standard spin is assumed:
// clockwise seen from above (azimuth decreasing) starting at azimuth +pi (the -x axis,
// behind the sensor, the centre of column 0 of the range image; points up to half a
// column before it count as at the start).
// Livox-style clouds without times are taken to be in firing order, evenly spread over
// one scan period.
#include <vector>

#include "liosam/core/config.hpp"
#include "liosam/core/types.hpp"

namespace liosam::frontend {

struct RingInference {
  enum class Source { ScanData, SensorTable, None };
  Source source = Source::None;
  int beams = 0;  // beams in the table used
};

/// Writes `ring` of every point (points with non-finite coordinates get -1). Source::None
/// (all rings -1) when the scan shows no beam structure.
RingInference inferRings(std::vector<LidarPoint>& points, const LidarConfig& lidar);

struct TimeInference {
  bool firing_order = false;  // spin and start read from the point order
  int spin = -1;              // -1 clockwise (azimuth decreasing), +1 counter-clockwise
  double start_azimuth = 0.0;  // radians
};

/// Writes `time` of every point from its azimuth (rings must be set; points with ring -1
/// take part with the spin found from the others).
TimeInference inferTimesFromAzimuth(std::vector<LidarPoint>& points, const LidarConfig& lidar);

/// time_i = scan_period * i / n, for clouds in firing order without azimuth structure.
void inferTimesFromOrder(std::vector<LidarPoint>& points, double scan_period);

/// Wraps an angle to (-pi, pi].
double wrapAngle(double a);

}  // namespace liosam::frontend
