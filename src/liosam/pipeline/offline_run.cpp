#include "liosam/pipeline/offline_run.hpp"

#include <chrono>
#include <stdexcept>
#include <type_traits>
#include <variant>

#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <tbb/task_arena.h>

#include "liosam/graph/gps_converter.hpp"
#include "liosam/io/bag_reader.hpp"
#include "liosam/io/prefetching_reader.hpp"
#include "liosam/output/progress_bar.hpp"
#include "liosam/output/resource_usage.hpp"
#include "liosam/pipeline/lio_sam_system.hpp"
#include "liosam/pipeline/run_outputs.hpp"
#include "liosam/pipeline/run_summary.hpp"

namespace liosam::pipeline {
namespace {

/// The cloud and IMU topics, and the GPS topic when GPS is on and the bag has it (a bag
/// without GPS is normal: the run goes on without, and says so).
std::vector<std::string> inputTopics(const Config& config, const io::BagReader& reader) {
  std::vector<std::string> topics = {config.topics.point_cloud, config.topics.imu};
  if (!config.gps.enable) return topics;
  if (reader.hasTopic(config.topics.gps)) {
    topics.push_back(config.topics.gps);
  } else {
    spdlog::warn("bag '{}' has no GPS topic '{}' (gpsTopic): running without GPS factors",
                 reader.path(), config.topics.gps);
  }
  return topics;
}

/// A bag message, its scan already through frontend::prepareScan (on the reading thread).
struct InputMessage {
  double stamp = 0.0;
  std::variant<ImuSample, frontend::PreparedScan, GpsFix> data;
};

std::optional<InputMessage> readPrepared(io::BagReader& bag, const Config& config) {
  std::optional<io::SensorMessage> message = bag.next();
  if (!message) return std::nullopt;
  InputMessage input;
  input.stamp = message->stamp();
  std::visit(
      [&](auto& data) {
        if constexpr (std::is_same_v<std::decay_t<decltype(data)>, LidarScan>) {
          // In an arena of its own, one thread: the front end's parallel loops then run on
          // this thread alone and leave the second core's worker to the estimator's
          // parallel association.
          static tbb::task_arena alone(1);
          alone.execute([&] { input.data = frontend::prepareScan(data, config); });
        } else {
          input.data = std::move(data);
        }
      },
      message->data);
  return input;
}

std::string progressText(const RunStatistics& stats, const LioSamSystem& lio) {
  const graph::GraphCounters g = lio.graphCounters();
  return fmt::format("{} scans, {} keyframes, {} loops, {} GPS", stats.scans(),
                     lio.counters().keyframes, g.loops.accepted, g.gps.added);
}

}  // namespace

nlohmann::json runBag(const Config& config, const RunOptions& options,
                      const std::atomic<bool>* interrupt) {
  io::ReaderOptions reader_options;
  reader_options.unknown_gps_variance = graph::unknownFixVariance(config);
  io::BagReader bag(options.bag, reader_options);
  bag.selectTopics(inputTopics(config, bag));
  RunOutputs outputs(options.out_dir, config.extrinsic.T_imu_lidar);
  LioSamSystem lio(config);
  RunStatistics stats;

  const double bag_start = bag.startTime();
  double bag_span = bag.endTime() - bag_start;
  if (options.max_duration > 0.0) bag_span = std::min(bag_span, options.max_duration);
  ProgressBar progress("liosam run", bag_span, options.quiet);
  const auto wall_start = std::chrono::steady_clock::now();

  auto consume = [&](const std::vector<odometry::ScanResult>& results) {
    for (const auto& r : results) {
      outputs.writeScan(r);
      stats.add(r);
      // The full cloud goes to disk: only the map at the end reads it again.
      if (r.keyframe_id) {
        const int id = *r.keyframe_id;
        outputs.writeKeyframeCloud(id, lio.keyframes()[static_cast<std::size_t>(id)].t,
                                   lio.takeKeyframeCloud(id));
      }
    }
  };
  bool interrupted = false;
  bool cut = false;  // --duration reached: scans still waiting for IMU past the cut are dropped
  double stream_time = 0.0;
  // The front end's motion-free part of the next scans runs ahead on the reading thread:
  // a pure function of each scan, so the run's result does not depend on the timing.
  io::PrefetchingReader<InputMessage> reader([&] { return readPrepared(bag, config); });
  while (auto message = reader.next()) {
    if (interrupt != nullptr && interrupt->load()) {
      interrupted = true;
      break;
    }
    stream_time = message->stamp - bag_start;
    if (options.max_duration > 0.0 && stream_time > options.max_duration) {
      cut = true;
      break;
    }
    if (auto* imu = std::get_if<ImuSample>(&message->data)) {
      lio.addImu(*imu);
    } else if (auto* scan = std::get_if<frontend::PreparedScan>(&message->data)) {
      lio.addScan(std::move(*scan));
    } else if (auto* fix = std::get_if<GpsFix>(&message->data)) {
      lio.addGps(*fix);
    }
    consume(lio.process());
    progress.update(stream_time, progressText(stats, lio));
    if (lio.extrinsicError()) break;  // what follows would fuse a lidar and an IMU that disagree
  }
  reader.stop();
  // At the end of the bag the last scans are processed with the IMU there is; at a cut
  // (--duration) they would be predicted from IMU samples held past the cut instead.
  if (!interrupted && !cut && !lio.extrinsicError()) consume(lio.process(/*flush=*/true));
  progress.finish(progressText(stats, lio));
  const auto maps_start = std::chrono::steady_clock::now();
  outputs.writeCorrectedTrajectory(lio.correctedTrajectory());
  outputs.writeMaps(lio.keyframes(), lio.keyframePoses(), lio.graph().exportGraph(),
                    config.output.map_leaf);
  const double maps_wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - maps_start).count();

  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  nlohmann::json summary = stats.toJson();
  summary["bag"] = options.bag;
  summary["config"] = config.source;
  summary["interrupted"] = interrupted;
  summary["stream_seconds"] = stream_time;
  summary["wall_seconds"] = wall;
  summary["map_writing_seconds"] = maps_wall;  // part of wall_seconds: trajectory, maps, graph
  summary["real_time_factor"] = wall > 0.0 ? stream_time / wall : 0.0;
  summary["peak_rss_mib"] = peakRssMiB();
  summary["cpu_seconds"] = cpuSeconds();
  summary["odometry"] = countersToJson(lio.counters());
  summary["input"] = readStatsToJson(bag.stats());
  summary["imu"] = imuStatsToJson(lio.imu());
  summary["graph"] = graphCountersToJson(lio.graphCounters());
  summary["extrinsic_check"] = extrinsicCheckToJson(lio.extrinsicCheck().stats());
  if (lio.extrinsicError()) summary["stopped"] = *lio.extrinsicError();
  outputs.writeSummary(summary);
  if (lio.extrinsicError())
    throw std::runtime_error(fmt::format("{}; the run stopped, outputs up to there in {}",
                                         *lio.extrinsicError(), options.out_dir));
  return summary;
}

}  // namespace liosam::pipeline
