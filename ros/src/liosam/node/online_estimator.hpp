#pragma once
// The node's processing thread around the shared estimator (pipeline::LioSamSystem, the one
// `liosam run` uses, with its global graph): it takes IMU samples, scans and GPS fixes from
// the InputQueue in arrival order, restores header-stamp order through the MeasurementGate,
// and feeds them exactly as the offline run does -- add one measurement, then process() -- so
// a stream without dropped scans gives the offline trajectory bit for bit. Results go to the handler on this thread, one call per processed
// scan, in stream order.
#include <atomic>
#include <deque>
#include <functional>
#include <mutex>
#include <optional>
#include <thread>
#include <utility>

#include "liosam/node/measurement_gate.hpp"
#include "liosam/node/input_queue.hpp"
#include "liosam/pipeline/lio_sam_system.hpp"

namespace liosam::node {

struct ProcessedScan {
  const odometry::ScanResult& result;
  const pipeline::LioSamSystem& system;  // keyframes() etc. are valid during the call
  double latency = 0.0;  // wall seconds from the scan's arrival at the node to now
  bool at_end = false;   // processed by finish() (end of stream), not online
};

using ResultHandler = std::function<void(const ProcessedScan&)>;

class OnlineEstimator {
 public:
  /// Starts the processing thread. The queue must outlive the estimator. The gate's lead
  /// is half of config.lidar.scan_period; `max_imu_hold` defaults to the offline reader's
  /// reorder window; `gps_window` (stamp seconds) applies when config.gps.enable.
  OnlineEstimator(const Config& config, InputQueue& queue, ResultHandler on_result,
                  double max_imu_hold = 1.0, double gps_window = 0.02);
  /// Calls finish().
  ~OnlineEstimator();
  OnlineEstimator(const OnlineEstimator&) = delete;
  OnlineEstimator& operator=(const OnlineEstimator&) = delete;

  /// Closes the queue, processes what it still holds, flushes the scans waiting for IMU
  /// (as `liosam run` does at the end of a bag) and joins the thread. Idempotent.
  void finish();

  /// A copy of the estimator's counters, updated after every measurement.
  odometry::OdometryCounters counters() const;
  /// A copy of the global graph's counters (GPS and loops), updated likewise.
  graph::GraphCounters graphCounters() const;
  /// GPS fixes fed out of stamp order because they came too late (MeasurementGate::lateGps).
  std::size_t lateGps() const { return late_gps_; }
  /// The estimator itself, for a last look once finish() has returned (the thread ended).
  const pipeline::LioSamSystem& system() const { return system_; }
  /// True once the thread stopped on an exception (logged); it then consumes nothing more.
  bool failed() const { return failed_; }
  /// Scans not fed because their stamp was not after the previous scan's (a restarted
  /// driver or bag, or a second publisher): the stamp order cannot be restored online.
  std::size_t scansOutOfOrder() const { return scans_out_of_order_; }

 private:
  void run();
  void feed(const std::vector<Measurement>& measurements);
  void deliver(const std::vector<odometry::ScanResult>& results);

  pipeline::LioSamSystem system_;
  InputQueue& queue_;
  ResultHandler on_result_;
  MeasurementGate gate_;
  bool at_end_ = false;  // the queue is closed: what follows is finish()'s flush
  std::optional<double> last_scan_stamp_;
  std::atomic<std::size_t> scans_out_of_order_{0};
  std::atomic<std::size_t> late_gps_{0};
  std::deque<std::pair<double, Clock::time_point>> arrivals_;  // stamps fed, not yet answered
  mutable std::mutex counters_mutex_;
  odometry::OdometryCounters counters_;
  graph::GraphCounters graph_counters_;
  std::atomic<bool> failed_{false};
  std::thread thread_;
};

}  // namespace liosam::node
