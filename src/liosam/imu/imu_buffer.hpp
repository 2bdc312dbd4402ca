#pragma once
// A time-ordered store of IMU samples as they arrive.
// push() rejects, counts and warns about samples that are not later than the newest one
// (duplicate time or out of order) or not finite; it counts a gap whenever two accepted
// samples are further apart than gap_factor / ImuConfig::rate.
#include <cstddef>
#include <deque>
#include <vector>

#include "liosam/core/config.hpp"
#include "liosam/core/types.hpp"

namespace liosam::imu {

struct ImuBufferStats {
  std::size_t accepted = 0;
  std::size_t duplicates = 0;    // same time as the newest sample
  std::size_t out_of_order = 0;  // older than the newest sample
  std::size_t non_finite = 0;
  std::size_t gaps = 0;
  double longest_gap = 0.0;      // s, largest spacing of accepted samples
};

class ImuBuffer {
 public:
  /// A gap is a spacing larger than gap_factor / config.rate.
  explicit ImuBuffer(const ImuConfig& config = {}, double gap_factor = 2.5);

  /// Appends a sample; false (counted, warned) when rejected.
  bool push(const ImuSample& sample);

  /// Drops samples older than t but keeps the 3 before it, so a window starting at t can
  /// still be interpolated with the full stencil.
  void pruneBefore(double t);

  bool empty() const { return samples_.empty(); }
  std::size_t size() const { return samples_.size(); }
  double frontTime() const;  // throws std::out_of_range when empty
  double backTime() const;
  const std::deque<ImuSample>& samples() const { return samples_; }

  /// The raw samples a preintegration or propagation over [t0, t1] needs: those inside,
  /// the 3 before the first one after t0, and the first one at or after t1 with 2 more.
  std::vector<ImuSample> samplesCovering(double t0, double t1) const;

  /// Samples with t0 < t < t1, with samples interpolated at t0 and t1 in front and behind
  /// (held from the nearest sample where the buffer does not reach). Empty when the buffer
  /// is or when t1 < t0.
  std::vector<ImuSample> between(double t0, double t1) const;

  /// The signal linearly interpolated at t (nearest sample held outside the buffer);
  /// throws std::out_of_range naming t when empty.
  ImuSample sampleAt(double t) const;

  /// Gaps (spacing > gap_factor / rate) inside [t0, t1].
  std::size_t gapsBetween(double t0, double t1) const;

  const ImuBufferStats& stats() const { return stats_; }
  double gapThreshold() const { return gap_threshold_; }

 private:
  std::deque<ImuSample> samples_;
  double gap_threshold_;
  ImuBufferStats stats_;
};

}  // namespace liosam::imu
