#pragma once
// Test support for the pipeline's end-to-end tests: `liosam run` (runBag) over a simulated
// recording written by sim::simulateToDirectory into `dir`/sim, and what the tests read back.
#include <fstream>
#include <functional>
#include <sstream>
#include <string>

#include "liosam/eval/evaluate.hpp"
#include "liosam/output/trajectory_file.hpp"
#include "liosam/pipeline/offline_run.hpp"

namespace liosam::pipeline::test {

/// runBag, quiet, over `bag` with `dir`/sim/params.yaml (after `configure`, e.g. to switch
/// GPS or loops), outputs in `dir`/`out`, the first `max_duration` s (0: all); returns the
/// run summary.
inline nlohmann::json runRecording(const std::string& dir, const std::string& bag,
                                   const std::string& out,
                                   const std::function<void(Config&)>& configure = {},
                                   double max_duration = 0.0) {
  RunOptions options;
  options.bag = bag;
  options.out_dir = dir + "/" + out;
  options.quiet = true;
  options.max_duration = max_duration;
  Config config = loadConfig(dir + "/sim/params.yaml");
  if (configure) configure(config);
  return runBag(config, options);
}

/// The run's trajectory.tum against the recording's ground truth.
inline eval::Result evaluateRun(const std::string& dir, const std::string& out) {
  return eval::evaluate(readTrajectory(dir + "/sim/groundtruth.tum"),
                        readTrajectory(dir + "/" + out + "/trajectory.tum"));
}

/// A whole file's bytes.
inline std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace liosam::pipeline::test
