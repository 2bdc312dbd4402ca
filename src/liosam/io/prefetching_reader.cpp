#include "liosam/io/prefetching_reader.hpp"

#include <algorithm>
#include <utility>

namespace liosam::io {

PrefetchingReader::PrefetchingReader(BagReader& bag, std::size_t capacity)
    : bag_(bag), capacity_(std::max<std::size_t>(capacity, 1)) {
  thread_ = std::thread([this] { readAhead(); });
}

PrefetchingReader::~PrefetchingReader() { stop(); }

void PrefetchingReader::readAhead() {
  while (true) {
    std::optional<SensorMessage> message;
    std::exception_ptr error;
    try {
      message = bag_.next();
    } catch (...) {
      error = std::current_exception();
    }
    std::unique_lock<std::mutex> lock(mutex_);
    if (!message) {
      error_ = error;
      finished_ = true;
      changed_.notify_all();
      return;
    }
    changed_.wait(lock, [&] { return stopping_ || queue_.size() < capacity_; });
    if (stopping_) return;
    queue_.push_back(std::move(*message));
    changed_.notify_all();
  }
}

std::optional<SensorMessage> PrefetchingReader::next() {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [&] { return stopping_ || finished_ || !queue_.empty(); });
  if (stopping_) return std::nullopt;
  if (!queue_.empty()) {
    SensorMessage message = std::move(queue_.front());
    queue_.pop_front();
    changed_.notify_all();
    return message;
  }
  if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
  return std::nullopt;
}

void PrefetchingReader::stop() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  changed_.notify_all();
  if (thread_.joinable()) thread_.join();
}

}  // namespace liosam::io
