#include "liosam/output/pcd_file.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>

namespace liosam {

static_assert(sizeof(MapPoint) == 16, "MapPoint must be four packed floats");

void writePcd(const std::string& path, const std::vector<MapPoint>& points) {
  const std::string tmp = path + ".part";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error(fmt::format("cannot write point cloud '{}'", path));
    out << "# .PCD v0.7 - Point Cloud Data file format\n"
        << "VERSION 0.7\nFIELDS x y z intensity\nSIZE 4 4 4 4\nTYPE F F F F\nCOUNT 1 1 1 1\n"
        << "WIDTH " << points.size() << "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\n"
        << "POINTS " << points.size() << "\nDATA binary\n";
    out.write(reinterpret_cast<const char*>(points.data()),
              static_cast<std::streamsize>(points.size() * sizeof(MapPoint)));
    if (!out) throw std::runtime_error(fmt::format("write failed for '{}'", tmp));
  }
  std::filesystem::rename(tmp, path);
}

std::vector<MapPoint> readPcd(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(fmt::format("cannot read point cloud '{}'", path));
  std::string line;
  std::size_t count = 0;
  bool fields_ok = false;
  while (std::getline(in, line)) {
    std::istringstream ss(line);
    std::string key;
    ss >> key;
    if (key == "FIELDS") fields_ok = line == "FIELDS x y z intensity";
    if (key == "POINTS") ss >> count;
    if (key == "DATA") {
      if (line != "DATA binary" || !fields_ok)
        throw std::runtime_error(fmt::format("'{}': only binary x y z intensity PCD is read", path));
      std::vector<MapPoint> points(count);
      in.read(reinterpret_cast<char*>(points.data()),
              static_cast<std::streamsize>(count * sizeof(MapPoint)));
      if (static_cast<std::size_t>(in.gcount()) != count * sizeof(MapPoint))
        throw std::runtime_error(fmt::format("'{}': truncated ({} points announced)", path, count));
      return points;
    }
  }
  throw std::runtime_error(fmt::format("'{}': no DATA line, not a PCD file", path));
}

}  // namespace liosam
