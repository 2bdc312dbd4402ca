#include "liosam/node/online_estimator.hpp"

#include <exception>

#include <spdlog/spdlog.h>

namespace liosam::node {

OnlineEstimator::OnlineEstimator(const Config& config, InputQueue& queue, ResultHandler on_result,
                                 double max_imu_hold, double gps_window)
    : system_(config),
      queue_(queue),
      on_result_(std::move(on_result)),
      gate_(/*lead=*/0.5 * config.lidar.scan_period, max_imu_hold,
            config.gps.enable ? gps_window : 0.0) {
  thread_ = std::thread([this] { run(); });
}

OnlineEstimator::~OnlineEstimator() { finish(); }

void OnlineEstimator::finish() {
  queue_.close();
  if (thread_.joinable()) thread_.join();
}

odometry::OdometryCounters OnlineEstimator::counters() const {
  std::lock_guard<std::mutex> lock(counters_mutex_);
  return counters_;
}

graph::GraphCounters OnlineEstimator::graphCounters() const {
  std::lock_guard<std::mutex> lock(counters_mutex_);
  return graph_counters_;
}

void OnlineEstimator::run() {
  try {
    std::vector<Measurement> released;
    while (auto item = queue_.pop()) {
      released.clear();
      if (auto* imu = std::get_if<ImuSample>(&*item)) {
        gate_.push(*imu, released);
        feed(released);
      } else if (auto* fix = std::get_if<GpsFix>(&*item)) {
        const double fed_up_to = gate_.released();
        gate_.push(*fix, released);
        if (gate_.lateGps() > late_gps_) {
          late_gps_ = gate_.lateGps();
          spdlog::warn("GPS fix at t={:.6f} came after measurements up to t={:.6f} were fed: fed late "
                       "({} so far)", fix->t, fed_up_to, late_gps_.load());
        }
        feed(released);
      } else {
        auto& queued = std::get<QueuedScan>(*item);
        const double stamp = queued.scan.stamp;
        if (last_scan_stamp_ && stamp <= *last_scan_stamp_) {
          ++scans_out_of_order_;
          spdlog::warn("scan at t={:.6f} skipped: not after the previous scan (t={:.6f})", stamp,
                       *last_scan_stamp_);
          continue;
        }
        last_scan_stamp_ = stamp;
        gate_.beforeScan(stamp, released);
        feed(released);
        arrivals_.emplace_back(stamp, queued.received);
        system_.addScan(queued.scan);
        deliver(system_.process());
        released.clear();
        gate_.afterScan(stamp, released);
        feed(released);
      }
    }
    at_end_ = true;
    released.clear();
    gate_.releaseAll(released);
    feed(released);
    deliver(system_.process(/*flush=*/true));
  } catch (const std::exception& e) {
    // Input the estimator cannot recover from: stop consuming and report; the owner decides
    // (the node shuts down with an error).
    spdlog::error("processing thread stopped: {}", e.what());
    failed_ = true;
    queue_.close();
  }
}

void OnlineEstimator::feed(const std::vector<Measurement>& measurements) {
  for (const Measurement& m : measurements) {
    if (const auto* imu = std::get_if<ImuSample>(&m)) {
      system_.addImu(*imu);
    } else {
      system_.addGps(std::get<GpsFix>(m));
    }
    deliver(system_.process());
  }
}

void OnlineEstimator::deliver(const std::vector<odometry::ScanResult>& results) {
  {
    std::lock_guard<std::mutex> lock(counters_mutex_);
    counters_ = system_.counters();
    graph_counters_ = system_.graphCounters();
  }
  for (const auto& result : results) {
    // Scans the estimator skipped (e.g. before the IMU could initialize) have no result.
    while (!arrivals_.empty() && arrivals_.front().first < result.stamp) arrivals_.pop_front();
    double latency = 0.0;
    if (!arrivals_.empty() && arrivals_.front().first == result.stamp) {
      latency = std::chrono::duration<double>(Clock::now() - arrivals_.front().second).count();
      arrivals_.pop_front();
    }
    on_result_(ProcessedScan{result, system_, latency, at_end_});
  }
}

}  // namespace liosam::node
