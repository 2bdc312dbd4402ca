#pragma once
// Scan Context place recognition (Kim & Kim, IROS 2018), for loop candidates that the
// Euclidean search misses because the drift exceeds its radius.
//
// Descriptor: the keyframe's full cloud in a gravity-aligned frame centred on the lidar with
// x along the lidar's heading (roll and pitch removed with the estimated attitude, which the
// IMU keeps drift-free), binned in polar coordinates: `rings` rings of equal width up to
// max_radius by `sectors` sectors of azimuth (sector 0 starts at azimuth -pi). Each bin
// holds the highest point's z + height_offset (the sensor height, so the ground is about 0;
// clamped at 0, empty bins 0).
// Ring key: the mean of each ring (row) - invariant to yaw - searched by brute force over
// the descriptors older than exclude_recent seconds; the `candidates` nearest ring keys are
// then compared with the full descriptor under every column shift, distance
//   d(shift) = 1 - mean over the columns non-empty in both of cos(query column j,
//                                                               candidate column j + shift)
// (1 when no column is shared). The best shift gives the yaw of the query relative to the
// candidate: yaw_query - yaw_candidate = shift * 2 pi / sectors. A match needs d below
// distance_threshold. Scan Context's authors and SC-LIO-SAM use 0.1-0.3 with 64-beam
// lidars; a VLP-16 fills far fewer bins, so the same place seen 1-3 m apart gives 0.35-0.45
// on the simulator's campus while places more than 30 m apart give 0.54 and more
// (scan_context_test), hence 0.45 here (the verification by registration decides anyway).
// Deterministic: brute-force searches, ties broken by the lower index / shift.
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "liosam/core/types.hpp"
#include "liosam/registration/point_cloud.hpp"

namespace liosam::graph {

struct ScanContextParams {
  int rings = 20;
  int sectors = 60;
  double max_radius = 80.0;    // m
  double height_offset = 2.0;  // m
  double distance_threshold = 0.45;
  int candidates = 10;         // ring-key neighbours compared in full
  double exclude_recent = 30.0;  // s (LoopConfig::time_diff)
};

struct ScanContext {
  Eigen::MatrixXf bins;      // rings x sectors
  Eigen::VectorXf ring_key;  // rings
};

/// The descriptor of a cloud in the lidar frame, with R_world_lidar giving roll and pitch.
ScanContext makeScanContext(const registration::PointCloud& cloud_lidar, const Mat3& R_world_lidar,
                            const ScanContextParams& params = {});

struct ScanContextMatch {
  int index = -1;         // in the database (keyframe order)
  double distance = 1.0;
  int shift = 0;          // columns
  double yaw = 0.0;       // rad, yaw of the query relative to the match, in (-pi, pi]
};

/// Best column shift between two descriptors of the same size.
ScanContextMatch compareScanContexts(const ScanContext& query, const ScanContext& candidate);

/// Heading of a rotation: the azimuth of its x axis in the world's horizontal plane.
double headingOf(const Mat3& R_world_sensor);

class ScanContextDatabase {
 public:
  explicit ScanContextDatabase(const ScanContextParams& params = {}) : params_(params) {}
  void add(ScanContext descriptor, double t);
  /// The best match below the threshold among descriptors older than t - exclude_recent.
  std::optional<ScanContextMatch> query(const ScanContext& descriptor, double t) const;
  const ScanContext& at(int index) const { return entries_.at(static_cast<std::size_t>(index)); }
  int size() const { return static_cast<int>(entries_.size()); }
  const ScanContextParams& params() const { return params_; }

 private:
  ScanContextParams params_;
  std::vector<ScanContext> entries_;
  std::vector<double> times_;
};

}  // namespace liosam::graph
