#pragma once
// Point-cloud maps as binary PCD v0.7 (x y z intensity, float32), readable by PCL, CloudCompare
// and RViz tools. Written to a temporary file and renamed, so an existing map is never left
// half-written.
#include <string>
#include <vector>

#include <Eigen/Core>

namespace liosam {

struct MapPoint {
  float x = 0.f, y = 0.f, z = 0.f, intensity = 0.f;
};

void writePcd(const std::string& path, const std::vector<MapPoint>& points);

/// Reads back a file written by writePcd (binary x y z intensity); throws on anything else.
std::vector<MapPoint> readPcd(const std::string& path);

}  // namespace liosam
