#include "liosam/io/reorder_buffer.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace liosam::io {

std::size_t approximateBytes(const SensorMessage& message) {
  std::size_t bytes = sizeof(SensorMessage) + message.topic.capacity();
  if (const auto* scan = std::get_if<LidarScan>(&message.data)) {
    bytes += scan->points.capacity() * sizeof(LidarPoint) + scan->frame_id.capacity();
  }
  return bytes;
}

ReorderBuffer::ReorderBuffer(double window, std::size_t max_bytes)
    : window_(window), max_bytes_(max_bytes) {}

bool ReorderBuffer::later(const Entry& a, const Entry& b) {
  return a.stamp != b.stamp ? a.stamp > b.stamp : a.sequence > b.sequence;
}

void ReorderBuffer::push(SensorMessage message) {
  const double stamp = message.stamp();
  const std::size_t size = approximateBytes(message);
  newest_ = newest_ ? std::fmax(*newest_, stamp) : stamp;
  heap_.push_back(Entry{stamp, next_sequence_++, size, std::move(message)});
  std::push_heap(heap_.begin(), heap_.end(), later);
  bytes_ += size;
}

std::optional<SensorMessage> ReorderBuffer::popReady() {
  if (heap_.empty()) return std::nullopt;
  const bool old_enough = heap_.front().stamp <= *newest_ - window_;
  if (!old_enough && bytes_ <= max_bytes_) return std::nullopt;
  return popOldest();
}

std::optional<SensorMessage> ReorderBuffer::popOldest() {
  if (heap_.empty()) return std::nullopt;
  std::pop_heap(heap_.begin(), heap_.end(), later);
  Entry entry = std::move(heap_.back());
  heap_.pop_back();
  bytes_ -= entry.bytes;
  return std::move(entry.message);
}

}  // namespace liosam::io
