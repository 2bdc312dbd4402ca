#pragma once
// Feeds the estimator in header-stamp order online, as `liosam run` feeds a bag, so that the
// node's trajectory is the offline one. The estimator's result depends on which IMU samples
// it holds when a scan is processed (offline: exactly those up to the first sample after the
// scan's end), so no IMU sample stamped after a scan may reach it before that scan -- yet a
// driver publishes a sweep about one period after its stamp, after those samples.
// The gate holds IMU samples and releases them
//   - up to a scan's stamp when that scan arrives, to be fed before it;
//   - up to `lead` past the newest scan's stamp, to be fed after it: scans of one topic arrive
//     in stamp order and are at least `lead` apart (lead = half a scan period), so no scan
//     stamped before those samples can still come;
//   - when a sample is `max_hold` seconds older than the newest one (no scan came: lidar
//     silent or dropped; the offline reader's reorder window is 1 s).
// Cost: with a driver, a scan is processed when the next one arrives rather than when the IMU
// covers it (about one period); for bags played with rosbag (a scan at its stamp), none.
#include <cstddef>
#include <deque>
#include <limits>
#include <vector>

#include "liosam/core/types.hpp"

namespace liosam::node {

class ImuGate {
 public:
  ImuGate(double lead, double max_hold) : lead_(lead), max_hold_(max_hold) {}

  /// Holds `sample`; appends to `release` what may now be fed.
  void push(const ImuSample& sample, std::vector<ImuSample>& release);
  /// A scan arrived: appends the held samples stamped at or before it (feed them first).
  void beforeScan(double scan_stamp, std::vector<ImuSample>& release);
  /// The scan was fed: appends the held samples up to scan_stamp + lead.
  void afterScan(double scan_stamp, std::vector<ImuSample>& release);
  /// Appends every held sample (end of the stream).
  void releaseAll(std::vector<ImuSample>& release);

  std::size_t held() const { return held_.size(); }

 private:
  void releaseUpTo(double t, std::vector<ImuSample>& release);

  double lead_;
  double max_hold_;
  double horizon_ = -std::numeric_limits<double>::infinity();  // newest scan + lead
  std::deque<ImuSample> held_;
};

}  // namespace liosam::node
