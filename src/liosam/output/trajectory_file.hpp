#pragma once
// Trajectory files. TUM: "t x y z qx qy qz qw" per line. KITTI: the 3x4 matrix [R|t] row-major
// per line, with the stamps in a sibling file (same name, ".times" suffix) since the format
// has none. Writers flush every line so a crash loses nothing already written.
#include <fstream>
#include <string>

#include "liosam/core/types.hpp"

namespace liosam {

enum class TrajectoryFormat { Tum, Kitti };

/// Reads a TUM or KITTI file (format from the column count); throws std::runtime_error
/// naming the file and line on a malformed line. KITTI stamps come from `<path>.times` when
/// it exists, else the line index.
Trajectory readTrajectory(const std::string& path);

/// Appends poses to a TUM or KITTI file as they are produced.
class TrajectoryWriter {
 public:
  TrajectoryWriter(const std::string& path, TrajectoryFormat format);
  void write(const StampedPose& pose);
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  TrajectoryFormat format_;
  std::ofstream out_;
  std::ofstream times_;
};

/// Writes a whole trajectory at once, replacing the file atomically (temporary, then rename).
void writeTrajectory(const std::string& path, const Trajectory& trajectory,
                     TrajectoryFormat format);

}  // namespace liosam
