#include "liosam/node/measurement_gate.hpp"

#include <algorithm>
#include <iterator>

namespace liosam::node {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

}  // namespace

double stampOf(const Measurement& m) {
  return std::visit([](const auto& v) { return v.t; }, m);
}

void MeasurementGate::push(const Measurement& m, std::vector<Measurement>& release) {
  const double t = stampOf(m);
  if (std::holds_alternative<GpsFix>(m)) {
    if (t < released_) ++late_gps_;
  } else {
    newest_imu_ = std::max(newest_imu_, t);
  }
  // After every held measurement stamped at or before it; IMU samples usually go last.
  auto at = held_.end();
  while (at != held_.begin() && stampOf(*std::prev(at)) > t) --at;
  held_.insert(at, m);
  releaseSafe(release);
}

void MeasurementGate::beforeScan(double scan_stamp, std::vector<Measurement>& release) {
  releaseWhile(scan_stamp, -kInfinity, release);
}

void MeasurementGate::afterScan(double scan_stamp, std::vector<Measurement>& release) {
  horizon_ = std::max(horizon_, scan_stamp + lead_);
  releaseSafe(release);
}

void MeasurementGate::releaseAll(std::vector<Measurement>& release) {
  releaseWhile(kInfinity, -kInfinity, release);
}

void MeasurementGate::releaseSafe(std::vector<Measurement>& release) {
  releaseWhile(std::min(horizon_, newest_imu_ - gps_window_), newest_imu_ - max_hold_, release);
}

void MeasurementGate::releaseWhile(double up_to, double older_than, std::vector<Measurement>& release) {
  while (!held_.empty() && (stampOf(held_.front()) <= up_to || stampOf(held_.front()) < older_than)) {
    released_ = std::max(released_, stampOf(held_.front()));
    release.push_back(held_.front());
    held_.pop_front();
  }
}

}  // namespace liosam::node
