#pragma once
// PrefetchingReader: a BagReader read ahead on a thread of its own, so that reading and
// decoding the next messages overlaps the processing of the current one (on a 2-core machine
// that takes the bag's I/O and PointCloud2 decoding off the estimator's path).
//
//   BagReader bag("run.bag");
//   bag.selectTopics({...});
//   PrefetchingReader reader(bag);
//   while (auto m = reader.next()) { ... }
//   reader.stop();  // before using `bag` again (e.g. its stats())
//
// The messages, their order and the reader's counters are exactly BagReader::next()'s, so a
// run stays deterministic. An exception thrown by the bag reader (corrupt bag) is rethrown by
// next() after the messages read before it, where a plain reader would have thrown it.
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>

#include "liosam/io/bag_reader.hpp"

namespace liosam::io {

class PrefetchingReader {
 public:
  /// Starts reading `bag` (topics already selected), holding at most `capacity` (>= 1)
  /// messages ahead of next(). `bag` must outlive this object and not be used until stop().
  explicit PrefetchingReader(BagReader& bag, std::size_t capacity = 64);
  ~PrefetchingReader();
  PrefetchingReader(const PrefetchingReader&) = delete;
  PrefetchingReader& operator=(const PrefetchingReader&) = delete;

  /// The next message, std::nullopt at the end of the stream (or after stop()).
  std::optional<SensorMessage> next();
  /// Stops reading ahead and joins the thread; the bag reader may then be used again.
  void stop();

 private:
  void readAhead();

  BagReader& bag_;
  std::size_t capacity_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<SensorMessage> queue_;
  bool finished_ = false;  // the bag reader returned the end or threw
  bool stopping_ = false;
  std::exception_ptr error_;
  std::thread thread_;
};

}  // namespace liosam::io
