#pragma once
// keyframe_clouds.bin: every keyframe's full de-skewed cloud (downsampled at the map leaf), in
// its own lidar frame, appended as the keyframe is made. The run keeps these clouds on disk
// instead of in memory (they are most of a keyframe's size) and reads them back once, at the
// end, to build map_cloud.pcd at the final poses; after a crash the file still holds every
// keyframe made so far, to rebuild the map from keyframes.tum.
//
// Layout, little-endian: the 8 bytes "LIOSAMKC", uint32 version (1); then per keyframe:
// int32 id, uint32 n, float64 t (the keyframe's time, s), n x float32 (x, y, z).
#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace liosam {

struct KeyframeCloud {
  int id = 0;
  double t = 0.0;
  std::vector<Eigen::Vector3f> points;  // lidar frame
};

class KeyframeCloudWriter {
 public:
  /// Creates (or replaces) the file; throws std::runtime_error naming it when it cannot.
  explicit KeyframeCloudWriter(const std::string& path);
  /// Appends one keyframe's cloud and flushes it to the file; throws naming the file when
  /// the write fails (e.g. the disk is full).
  void append(int id, double t, const std::vector<Eigen::Vector3f>& points);
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::ofstream out_;
};

/// Reads the records of a file written by KeyframeCloudWriter, in file order.
class KeyframeCloudReader {
 public:
  /// Throws std::runtime_error naming the file when it is missing or not such a file.
  explicit KeyframeCloudReader(const std::string& path);
  /// The next record; false at the end of the file, or at a record cut short (a run killed
  /// while writing it) or corrupt, which damaged() then tells.
  bool next(KeyframeCloud* cloud);
  bool damaged() const { return damaged_; }

 private:
  std::string path_;
  std::ifstream in_;
  bool damaged_ = false;
};

}  // namespace liosam
