#pragma once
// A time-ordered store of IMU samples as they arrive.
// push() rejects, counts and warns about samples that are not later than the newest one
// (duplicate time or out of order) or not finite; it counts a gap whenever two accepted
// samples are further apart than gap_factor / ImuConfig::rate. The rate is checked against
// the median spacing of the first kRateSamples samples: when they disagree by more than
// kRateTolerance (a wrong imuRate in the config), it warns once, judges gaps by the measured
// rate from then on and recounts those first spacings. Gap warnings wait for the rate to be
// settled, then come for the 1st, 10th, 100th... gap and for every new longest one. It also counts (and keeps)
// samples that look clipped: a gyro axis beyond kSaturationGyro or an accelerometer axis
// beyond kSaturationAcc holding the very same value for kSaturationRun samples in a row, as
// a saturated sensor reports its full-scale code (real measurements carry noise and never
// repeat exactly at such rates).
#include <array>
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
  std::size_t saturated = 0;     // accepted samples that look clipped (see above)
  double measured_rate = 0.0;    // Hz, from the first kRateSamples spacings (0 before)
  bool rate_mismatch = false;    // the configured rate was replaced by the measured one
};

class ImuBuffer {
 public:
  /// A gap is a spacing larger than gap_factor / config.rate.
  explicit ImuBuffer(const ImuConfig& config = {}, double gap_factor = 2.5);

  static constexpr double kSaturationGyro = 1.0;  // rad/s
  static constexpr double kSaturationAcc = 20.0;  // m/s^2
  static constexpr int kSaturationRun = 3;
  static constexpr std::size_t kRateSamples = 50;
  static constexpr double kRateTolerance = 1.5;  // factor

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

  /// The largest spacing of consecutive samples over [t0, t1] (including the spacings
  /// that straddle t0 and t1); 0 when fewer than two samples are involved.
  double longestSpacing(double t0, double t1) const;

  const ImuBufferStats& stats() const { return stats_; }
  double gapThreshold() const { return gap_threshold_; }

 private:
  /// Whether `sample` continues a run of identical large values on some axis.
  bool looksClipped(const ImuSample& sample);
  /// Counts (and warns about) a spacing that is a gap; `t` is the sample after it.
  void judgeSpacing(double spacing, double t, bool longest);
  /// Settles the rate from the first spacings (recounting their gaps on a mismatch).
  void settleRate();

  std::deque<ImuSample> samples_;
  double gap_factor_, configured_rate_, gap_threshold_;
  std::vector<double> first_spacings_;  // until the rate is settled
  bool rate_settled_ = false;
  ImuBufferStats stats_;
  std::array<int, 6> repeats_{};  // per axis (gyro xyz, acc xyz): samples of the current run
};

}  // namespace liosam::imu
