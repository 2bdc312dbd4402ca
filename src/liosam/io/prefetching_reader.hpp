#pragma once
// PrefetchingReader: a message source (e.g. BagReader::next) read ahead on a thread of its
// own, so that reading, decoding and preparing the next messages overlaps the processing of
// the current one (on a 2-core machine that takes the bag's I/O, the PointCloud2 decoding
// and the front end's motion-free part off the estimator's path).
//
//   BagReader bag("run.bag");
//   bag.selectTopics({...});
//   PrefetchingReader<SensorMessage> reader([&] { return bag.next(); });
//   while (auto m = reader.next()) { ... }
//   reader.stop();  // before using `bag` again (e.g. its stats())
//
// The messages, their order and the source's side effects (e.g. the reader's counters) are
// exactly those of calling `read` in a loop, so a run stays deterministic. An exception
// thrown by `read` (corrupt bag) is rethrown by next() after the messages read before it,
// where a plain loop would have thrown it.
#include <algorithm>
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <exception>
#include <functional>
#include <mutex>
#include <optional>
#include <thread>
#include <utility>

namespace liosam::io {

template <typename Message>
class PrefetchingReader {
 public:
  /// Starts calling `read` (std::nullopt marks the end) on a thread, holding at most
  /// `capacity` (>= 1) messages ahead of next(). Whatever `read` uses must outlive this
  /// object and not be touched by others until stop().
  explicit PrefetchingReader(std::function<std::optional<Message>()> read, std::size_t capacity = 64)
      : read_(std::move(read)), capacity_(std::max<std::size_t>(capacity, 1)) {
    thread_ = std::thread([this] { readAhead(); });
  }
  ~PrefetchingReader() { stop(); }
  PrefetchingReader(const PrefetchingReader&) = delete;
  PrefetchingReader& operator=(const PrefetchingReader&) = delete;

  /// The next message, std::nullopt at the end of the stream (or after stop()).
  std::optional<Message> next() {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait(lock, [&] { return stopping_ || finished_ || !queue_.empty(); });
    if (stopping_) return std::nullopt;
    if (!queue_.empty()) {
      Message message = std::move(queue_.front());
      queue_.pop_front();
      changed_.notify_all();
      return message;
    }
    if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
    return std::nullopt;
  }

  /// Stops reading ahead and joins the thread; the source may then be used again.
  void stop() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stopping_ = true;
    }
    changed_.notify_all();
    if (thread_.joinable()) thread_.join();
  }

 private:
  void readAhead() {
    while (true) {
      std::optional<Message> message;
      std::exception_ptr error;
      try {
        message = read_();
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

  std::function<std::optional<Message>()> read_;
  std::size_t capacity_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Message> queue_;
  bool finished_ = false;  // the source returned the end or threw
  bool stopping_ = false;
  std::exception_ptr error_;
  std::thread thread_;
};

}  // namespace liosam::io
