#pragma once
// `liosam run`: a ROS1 bag through the whole system, as fast as the CPU allows, with the same
// result every time (scans are processed at defined points of the header-time stream, never
// on a wall-clock thread).
#include <atomic>
#include <string>

#include <nlohmann/json.hpp>

#include "liosam/core/config.hpp"

namespace liosam::pipeline {

struct RunOptions {
  std::string bag;
  std::string out_dir;
  bool quiet = false;
  double max_duration = 0.0;  // s of the bag to process from its start; 0 = all
};

/// Runs the bag; returns the run summary (also written to out_dir/summary.json). Stops early,
/// writing everything computed so far, when `*interrupt` becomes true. Throws io::BagError /
/// ConfigError / std::runtime_error with a one-line message for unusable input, and
/// std::runtime_error naming the extrinsic when the data disagree with it (after writing
/// the outputs and the summary of the scans processed until then).
nlohmann::json runBag(const Config& config, const RunOptions& options,
                      const std::atomic<bool>* interrupt = nullptr);

}  // namespace liosam::pipeline
