#pragma once
// Restores header-stamp order across topics. Bags are stored in record (arrival) order, and a
// lidar sweep arrives ~0.1 s after its stamp while IMU samples arrive at once, so messages
// are held until a message stamped `window` seconds later has been pushed, then released
// oldest first. Equal stamps leave in push order (deterministic). Memory is bounded: when the
// held messages exceed `max_bytes`, the oldest is released early.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "liosam/io/sensor_message.hpp"

namespace liosam::io {

class ReorderBuffer {
 public:
  ReorderBuffer(double window, std::size_t max_bytes);

  void push(SensorMessage message);
  /// The oldest message once it is `window` older than the newest pushed, or when over budget.
  std::optional<SensorMessage> popReady();
  /// The oldest message regardless of the window (to drain at the end of the bag).
  std::optional<SensorMessage> popOldest();

  bool empty() const { return heap_.empty(); }
  std::size_t size() const { return heap_.size(); }
  std::size_t bytes() const { return bytes_; }

 private:
  struct Entry {
    double stamp;
    std::uint64_t sequence;
    std::size_t bytes;
    SensorMessage message;
  };
  static bool later(const Entry& a, const Entry& b);

  double window_;
  std::size_t max_bytes_;
  std::vector<Entry> heap_;  // min-heap on (stamp, sequence)
  std::uint64_t next_sequence_ = 0;
  std::size_t bytes_ = 0;
  std::optional<double> newest_;
};

/// Approximate heap memory held by one message.
std::size_t approximateBytes(const SensorMessage& message);

}  // namespace liosam::io
