#pragma once
// The hand-over from the ROS callbacks to the processing thread: one FIFO of measurements in
// arrival order, so the estimator sees them as `liosam run` sees a bag's stream.
//   IMU samples and GPS fixes are never dropped: they are small and the thread consumes them
//   in microseconds, so their backlog only grows while a scan is being processed.
//   Scans are bounded: when `max_scans` already wait, the OLDEST waiting scan is dropped
//   (counted) to make room, so the estimator works on recent data and the lag stays bounded.
// All methods are thread-safe; push never waits for the consumer.
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <mutex>
#include <optional>
#include <variant>

#include "liosam/core/types.hpp"

namespace liosam::node {

using Clock = std::chrono::steady_clock;

struct QueuedScan {
  LidarScan scan;
  Clock::time_point received;  // when the callback got the message
};

using QueueItem = std::variant<ImuSample, QueuedScan, GpsFix>;

struct InputQueueStats {
  std::size_t imu_in = 0, gps_in = 0, scans_in = 0;
  std::size_t scans_dropped = 0;             // oldest waiting scans discarded for newer ones
  std::size_t max_measurements_waiting = 0;  // largest IMU + GPS backlog seen
  std::size_t max_scans_waiting = 0;
};

class InputQueue {
 public:
  /// `max_scans` >= 1 scans may wait for the processing thread.
  explicit InputQueue(std::size_t max_scans);

  void pushImu(const ImuSample& sample);
  void pushGps(const GpsFix& fix);
  /// Appends the scan; returns the stamp of the scan dropped to make room, if any.
  std::optional<double> pushScan(QueuedScan scan);

  /// The oldest item; blocks while the queue is empty and open. nullopt once closed and empty.
  std::optional<QueueItem> pop();
  /// Wakes the consumer; items already queued are still delivered, new pushes are ignored.
  void close();

  InputQueueStats stats() const;

 private:
  /// Appends an IMU sample or GPS fix and counts it in `counter` (nothing once closed).
  void pushMeasurement(QueueItem item, std::size_t InputQueueStats::*counter);

  const std::size_t max_scans_;
  mutable std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<QueueItem> items_;
  std::size_t scans_waiting_ = 0;
  bool closed_ = false;
  InputQueueStats stats_;
};

}  // namespace liosam::node
