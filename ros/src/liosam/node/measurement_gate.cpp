#include "liosam/node/imu_gate.hpp"

#include <algorithm>

namespace liosam::node {

void ImuGate::push(const ImuSample& sample, std::vector<ImuSample>& release) {
  held_.push_back(sample);
  while (!held_.empty() && (held_.front().t <= horizon_ || held_.front().t < sample.t - max_hold_)) {
    release.push_back(held_.front());
    held_.pop_front();
  }
}

void ImuGate::beforeScan(double scan_stamp, std::vector<ImuSample>& release) {
  releaseUpTo(scan_stamp, release);
}

void ImuGate::afterScan(double scan_stamp, std::vector<ImuSample>& release) {
  horizon_ = std::max(horizon_, scan_stamp + lead_);
  releaseUpTo(horizon_, release);
}

void ImuGate::releaseAll(std::vector<ImuSample>& release) {
  release.insert(release.end(), held_.begin(), held_.end());
  held_.clear();
}

void ImuGate::releaseUpTo(double t, std::vector<ImuSample>& release) {
  while (!held_.empty() && held_.front().t <= t) {
    release.push_back(held_.front());
    held_.pop_front();
  }
}

}  // namespace liosam::node
