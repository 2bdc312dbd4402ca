#pragma once
// Shared pieces of the end-to-end robustness tests: simulated recordings made once per build
// directory (guarded by a file lock, so parallel ctest processes wait for one simulation),
// a run of `liosam run`'s pipeline::runBag on a rewritten bag, and the checks every case
// makes (no NaN/Inf in any output, error against ground truth).
#include <string>

#include <nlohmann/json.hpp>

#include "liosam/core/config.hpp"
#include "liosam/eval/evaluate.hpp"
#include "liosam/faults/bag_rewrite.hpp"
#include "liosam/sim/scenario.hpp"

namespace liosam::faults::test {

struct Recording {
  std::string dir, bag, groundtruth, params;
};

/// The recording of `options` under `key` in this build's robustness data directory,
/// simulated on first use.
Recording simulated(const std::string& key, const sim::ScenarioOptions& options);

/// The campus recording most cases rewrite: 25 s (its world gives a clean start; the 20 s one
/// starts degenerate, ATE 0.28 m), 16 beams, 200 Hz 9-axis IMU.
const Recording& campus();

struct CaseResult {
  std::string out_dir;
  nlohmann::json summary;
  eval::Result error;  // against the recording's ground truth (SE3-aligned)
  RewriteCounts rewrite;  // what the fault did to the bag (runFault only)
};

/// The output directory of the case `name`.
std::string caseDir(const std::string& name);
/// Runs `bag` with `config` into a fresh output directory, caseDir(name).
CaseResult runCase(const std::string& name, const std::string& bag, const Config& config,
                   const Recording& recording);
/// The drive recording the GPS cases rewrite: its first 30 s (about 400 m at up to 15 m/s,
/// GPS sigma 1 m), long enough for the graph to align GPS to the map and add GPS factors.
const Recording& drive();

/// The rotation recording: 17 s of a handheld turned at up to ~200 deg/s (14.5 s of it).
const Recording& rotation();

/// Rewrites `recording` with `fault` (liosam inject-fault syntax) and runs it.
CaseResult runFault(const std::string& name, const std::string& fault, const Recording& recording = campus());

/// Empty when every text output of `dir` is free of nan/inf and every point of its PCD maps
/// and keyframe clouds is finite; otherwise names the first offending file and line.
std::string nonFiniteOutput(const std::string& dir);

}  // namespace liosam::faults::test
