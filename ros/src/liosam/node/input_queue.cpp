#include "liosam/node/input_queue.hpp"

#include <algorithm>
#include <stdexcept>

namespace liosam::node {

InputQueue::InputQueue(std::size_t max_scans) : max_scans_(max_scans) {
  if (max_scans_ == 0) throw std::invalid_argument("InputQueue: max_scans must be >= 1");
}

void InputQueue::pushMeasurement(QueueItem item, std::size_t InputQueueStats::*counter) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (closed_) return;
    items_.push_back(std::move(item));
    ++(stats_.*counter);
    stats_.max_measurements_waiting =
        std::max(stats_.max_measurements_waiting, items_.size() - scans_waiting_);
  }
  ready_.notify_one();
}

void InputQueue::pushImu(const ImuSample& sample) { pushMeasurement(sample, &InputQueueStats::imu_in); }

void InputQueue::pushGps(const GpsFix& fix) { pushMeasurement(fix, &InputQueueStats::gps_in); }

std::optional<double> InputQueue::pushScan(QueuedScan scan) {
  std::optional<double> dropped;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (closed_) return std::nullopt;
    ++stats_.scans_in;
    if (scans_waiting_ == max_scans_) {
      const auto oldest = std::find_if(items_.begin(), items_.end(), [](const QueueItem& item) {
        return std::holds_alternative<QueuedScan>(item);
      });
      dropped = std::get<QueuedScan>(*oldest).scan.stamp;
      items_.erase(oldest);
      --scans_waiting_;
      ++stats_.scans_dropped;
    }
    items_.emplace_back(std::move(scan));
    ++scans_waiting_;
    stats_.max_scans_waiting = std::max(stats_.max_scans_waiting, scans_waiting_);
  }
  ready_.notify_one();
  return dropped;
}

std::optional<QueueItem> InputQueue::pop() {
  std::unique_lock<std::mutex> lock(mutex_);
  ready_.wait(lock, [this] { return closed_ || !items_.empty(); });
  if (items_.empty()) return std::nullopt;
  QueueItem item = std::move(items_.front());
  items_.pop_front();
  if (std::holds_alternative<QueuedScan>(item)) --scans_waiting_;
  return item;
}

void InputQueue::close() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    closed_ = true;
  }
  ready_.notify_all();
}

InputQueueStats InputQueue::stats() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return stats_;
}

}  // namespace liosam::node
