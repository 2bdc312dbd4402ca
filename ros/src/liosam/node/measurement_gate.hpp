#pragma once
// Feeds the estimator in header-stamp order online, as `liosam run` feeds a bag, so that the
// node's trajectory is the offline one. The estimator's result depends on which IMU samples
// (and GPS fixes) it holds when a scan is processed (offline: exactly those stamped up to the
// first IMU sample after the scan's end), so no measurement stamped after a scan may reach it
// before that scan -- yet a driver publishes a sweep about one period after its stamp, after
// those samples.
// The gate holds IMU samples and GPS fixes in stamp order (equal stamps: arrival order, as
// the offline reader keeps record order) and releases them
//   - up to a scan's stamp when that scan arrives, to be fed before it;
//   - up to `lead` past the newest scan's stamp, to be fed after it: scans of one topic arrive
//     in stamp order and are at least `lead` apart (lead = half a scan period), so no scan
//     stamped before those measurements can still come -- and, with GPS, only once an IMU
//     sample `gps_window` newer has arrived, so that a fix published just before some IMU
//     samples but delivered after them (another connection: rosbag play publishes a fix and
//     the next IMU sample microseconds apart) still takes its place before them;
//   - when they are `max_hold` seconds older than the newest IMU sample (no scan came: lidar
//     silent or dropped; the offline reader's reorder window is 1 s).
// A fix stamped before a measurement already released (a GPS pipeline slower than that) is
// released with the next release and counted as late: its place in the offline order is gone.
// Cost: with a driver, a scan is processed when the next one arrives rather than when the IMU
// covers it (about one period); for bags played with rosbag (a scan at its stamp), none;
// with GPS, gps_window more.
#include <cstddef>
#include <deque>
#include <limits>
#include <variant>
#include <vector>

#include "liosam/core/types.hpp"

namespace liosam::node {

using Measurement = std::variant<ImuSample, GpsFix>;

double stampOf(const Measurement& m);

class MeasurementGate {
 public:
  MeasurementGate(double lead, double max_hold, double gps_window = 0.0)
      : lead_(lead), max_hold_(max_hold), gps_window_(gps_window) {}

  /// Holds `m`; appends to `release` what may now be fed.
  void push(const Measurement& m, std::vector<Measurement>& release);
  /// A scan arrived: appends the held measurements stamped at or before it (feed them first).
  void beforeScan(double scan_stamp, std::vector<Measurement>& release);
  /// The scan was fed: appends the held measurements up to scan_stamp + lead.
  void afterScan(double scan_stamp, std::vector<Measurement>& release);
  /// Appends everything held (end of the stream).
  void releaseAll(std::vector<Measurement>& release);

  std::size_t held() const { return held_.size(); }
  /// GPS fixes that came after a later-stamped measurement had been released.
  std::size_t lateGps() const { return late_gps_; }
  /// The newest stamp released so far (-infinity before the first release).
  double released() const { return released_; }

 private:
  /// Releases from the front what is at or before `up_to` or older than `older_than`.
  void releaseWhile(double up_to, double older_than, std::vector<Measurement>& release);
  /// The horizon and max_hold rules.
  void releaseSafe(std::vector<Measurement>& release);

  double lead_;
  double max_hold_;
  double gps_window_;
  double horizon_ = -std::numeric_limits<double>::infinity();     // newest scan + lead
  double newest_imu_ = -std::numeric_limits<double>::infinity();  // newest IMU stamp held or fed
  double released_ = -std::numeric_limits<double>::infinity();  // newest stamp released
  std::deque<Measurement> held_;  // stamp order
  std::size_t late_gps_ = 0;
};

}  // namespace liosam::node
