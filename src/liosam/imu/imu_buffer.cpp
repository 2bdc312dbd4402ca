#include "liosam/imu/imu_buffer.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "liosam/imu/imu_signal.hpp"

namespace liosam::imu {
namespace {

/// Warns on the 1st, 10th, 100th, ... occurrence so a bad stream cannot flood the log.
void warnCounted(std::size_t count, const char* what, double t) {
  std::size_t p = 1;
  while (p < count) p *= 10;
  if (p == count) spdlog::warn("IMU sample at t={:.6f} rejected: {} ({} so far)", t, what, count);
}

auto firstAfter(const std::deque<ImuSample>& s, double t) {
  return std::upper_bound(s.begin(), s.end(), t, [](double x, const ImuSample& a) { return x < a.t; });
}

}  // namespace

ImuBuffer::ImuBuffer(const ImuConfig& config, double gap_factor)
    : gap_factor_(gap_factor),
      configured_rate_(config.rate > 0.0 ? config.rate : ImuConfig{}.rate),
      gap_threshold_(gap_factor / configured_rate_) {}

bool ImuBuffer::push(const ImuSample& sample) {
  if (!isFinite(sample)) {
    warnCounted(++stats_.non_finite, "value or time not finite", sample.t);
    return false;
  }
  if (!samples_.empty()) {
    const double last = samples_.back().t;
    if (sample.t == last) {
      warnCounted(++stats_.duplicates, "duplicate time", sample.t);
      return false;
    }
    if (sample.t < last) {
      warnCounted(++stats_.out_of_order, "older than the newest sample", sample.t);
      return false;
    }
    const double spacing = sample.t - last;
    const bool longest = spacing > stats_.longest_gap;
    stats_.longest_gap = std::max(stats_.longest_gap, spacing);
    judgeSpacing(spacing, sample.t, longest);
    if (!rate_settled_) {
      first_spacings_.push_back(spacing);
      if (first_spacings_.size() == kRateSamples) settleRate();
    }
  }
  if (looksClipped(sample)) {
    ++stats_.saturated;
    std::size_t p = 1;
    while (p < stats_.saturated) p *= 10;
    if (p == stats_.saturated) {
      spdlog::warn("IMU sample at t={:.6f} looks clipped (saturated sensor; {} so far)", sample.t,
                   stats_.saturated);
    }
  }
  samples_.push_back(sample);
  ++stats_.accepted;
  return true;
}

void ImuBuffer::judgeSpacing(double spacing, double t, bool longest) {
  if (spacing <= gap_threshold_) return;
  ++stats_.gaps;
  std::size_t p = 1;
  while (p < stats_.gaps) p *= 10;
  if (rate_settled_ && (p == stats_.gaps || longest)) {
    spdlog::warn("IMU gap of {:.4f} s before t={:.6f} ({} gaps so far)", spacing, t, stats_.gaps);
  }
}

void ImuBuffer::settleRate() {
  rate_settled_ = true;
  std::vector<double> sorted = first_spacings_;
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  stats_.measured_rate = 1.0 / sorted[sorted.size() / 2];
  const double ratio = stats_.measured_rate / configured_rate_;
  if (ratio <= kRateTolerance && ratio >= 1.0 / kRateTolerance) {
    first_spacings_ = {};
    if (stats_.gaps > 0) {  // not warned about while the rate was unknown
      spdlog::warn("IMU: {} gaps in the first {} samples (longest {:.4f} s)", stats_.gaps,
                   kRateSamples, stats_.longest_gap);
    }
    return;
  }
  stats_.rate_mismatch = true;
  const double old_threshold = gap_threshold_;
  gap_threshold_ = gap_factor_ / stats_.measured_rate;
  for (double spacing : first_spacings_) {
    if (spacing > old_threshold) --stats_.gaps;
    if (spacing > gap_threshold_) ++stats_.gaps;
  }
  first_spacings_ = {};
  spdlog::warn("IMU samples arrive at {:.1f} Hz but the config says imuRate {:.1f} Hz; gaps are "
               "judged by the measured rate from now on (fix imuRate)",
               stats_.measured_rate, configured_rate_);
}

bool ImuBuffer::looksClipped(const ImuSample& sample) {
  bool clipped = false;
  for (int k = 0; k < 6; ++k) {
    const double value = k < 3 ? sample.gyro[k] : sample.acc[k - 3];
    const double limit = k < 3 ? kSaturationGyro : kSaturationAcc;
    const bool repeat = !samples_.empty() && std::abs(value) > limit &&
                        value == (k < 3 ? samples_.back().gyro[k] : samples_.back().acc[k - 3]);
    repeats_[k] = repeat ? repeats_[k] + 1 : 1;
    clipped = clipped || repeats_[k] >= kSaturationRun;
  }
  return clipped;
}

void ImuBuffer::pruneBefore(double t) {
  const auto first_at_or_after =
      std::lower_bound(samples_.begin(), samples_.end(), t,
                       [](const ImuSample& a, double x) { return a.t < x; });
  const std::ptrdiff_t drop = std::max<std::ptrdiff_t>(0, (first_at_or_after - samples_.begin()) - 3);
  samples_.erase(samples_.begin(), samples_.begin() + drop);
}

double ImuBuffer::frontTime() const {
  if (samples_.empty()) throw std::out_of_range("ImuBuffer::frontTime: buffer is empty");
  return samples_.front().t;
}

double ImuBuffer::backTime() const {
  if (samples_.empty()) throw std::out_of_range("ImuBuffer::backTime: buffer is empty");
  return samples_.back().t;
}

std::vector<ImuSample> ImuBuffer::samplesCovering(double t0, double t1) const {
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(samples_.size());
  const std::ptrdiff_t lo = std::max<std::ptrdiff_t>(0, (firstAfter(samples_, t0) - samples_.begin()) - 3);
  const auto first_at_or_after_t1 =
      std::lower_bound(samples_.begin(), samples_.end(), t1,
                       [](const ImuSample& a, double x) { return a.t < x; });
  const std::ptrdiff_t hi = std::min(n, (first_at_or_after_t1 - samples_.begin()) + 3);
  if (hi <= lo) return {};
  return std::vector<ImuSample>(samples_.begin() + lo, samples_.begin() + hi);
}

ImuSample ImuBuffer::sampleAt(double t) const {
  if (samples_.empty()) {
    throw std::out_of_range(fmt::format("IMU sample at t={:.6f}: buffer is empty", t));
  }
  const auto it = firstAfter(samples_, t);
  ImuSample out;
  if (it == samples_.begin()) {
    out = samples_.front();
  } else if (it == samples_.end()) {
    out = samples_.back();
  } else {
    return interpolateSample(*(it - 1), *it, t);
  }
  out.t = t;
  return out;
}

std::vector<ImuSample> ImuBuffer::between(double t0, double t1) const {
  std::vector<ImuSample> out;
  if (samples_.empty() || t1 < t0) return out;
  out.push_back(sampleAt(t0));
  for (auto it = firstAfter(samples_, t0); it != samples_.end() && it->t < t1; ++it) {
    out.push_back(*it);
  }
  if (t1 > t0) out.push_back(sampleAt(t1));
  return out;
}

double ImuBuffer::longestSpacing(double t0, double t1) const {
  double longest = 0.0;
  auto it = firstAfter(samples_, t0);
  if (it != samples_.begin()) --it;
  for (; it != samples_.end() && it + 1 != samples_.end() && it->t < t1; ++it) {
    longest = std::max(longest, (it + 1)->t - it->t);
  }
  return longest;
}

}  // namespace liosam::imu
