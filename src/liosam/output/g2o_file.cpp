#include "liosam/output/g2o_file.hpp"

#include <filesystem>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>

namespace liosam {
namespace {

std::string poseText(const Pose& T) {
  const Quat q(T.linear());
  const Vec3 p = T.translation();
  return fmt::format("{:.9g} {:.9g} {:.9g} {:.9g} {:.9g} {:.9g} {:.9g}", p.x(), p.y(), p.z(),
                     q.x(), q.y(), q.z(), q.w());
}

bool readPose(std::istringstream& in, Pose& T) {
  double x, y, z, qx, qy, qz, qw;
  if (!(in >> x >> y >> z >> qx >> qy >> qz >> qw)) return false;
  const Quat q = Quat(qw, qx, qy, qz);
  if (!std::isfinite(q.norm()) || q.norm() < 1e-9) return false;
  T = Pose::Identity();
  T.linear() = q.normalized().toRotationMatrix();
  T.translation() = Vec3(x, y, z);
  return true;
}

}  // namespace

PoseGraphExport readG2o(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(fmt::format("cannot read graph '{}'", path));
  PoseGraphExport graph;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    std::istringstream fields(line);
    std::string tag;
    fields >> tag;
    bool ok = true;
    if (tag == "VERTEX_SE3:QUAT") {
      std::size_t id = 0;
      Pose T;
      ok = static_cast<bool>(fields >> id) && readPose(fields, T) && id < 100000000;
      if (ok) {
        if (graph.vertices.size() <= id) graph.vertices.resize(id + 1, Pose::Identity());
        graph.vertices[id] = T;
      }
    } else if (tag == "EDGE_SE3:QUAT") {
      GraphEdge e;
      ok = static_cast<bool>(fields >> e.from >> e.to) && readPose(fields, e.relative);
      for (int r = 0; r < 6 && ok; ++r)
        for (int c = r; c < 6 && ok; ++c) {
          ok = static_cast<bool>(fields >> e.information(r, c));
          e.information(c, r) = e.information(r, c);
        }
      if (ok) graph.edges.push_back(e);
    }
    if (!ok) throw std::runtime_error(fmt::format("graph '{}', line {}: malformed {}", path, number, tag));
  }
  return graph;
}

void writeG2o(const std::string& path, const PoseGraphExport& graph) {
  const std::string tmp = path + ".part";
  {
    std::ofstream out(tmp, std::ios::trunc);
    if (!out) throw std::runtime_error(fmt::format("cannot write graph '{}'", path));
    for (std::size_t i = 0; i < graph.vertices.size(); ++i)
      out << "VERTEX_SE3:QUAT " << i << ' ' << poseText(graph.vertices[i]) << '\n';
    for (const auto& e : graph.edges) {
      out << "EDGE_SE3:QUAT " << e.from << ' ' << e.to << ' ' << poseText(e.relative);
      for (int r = 0; r < 6; ++r)
        for (int c = r; c < 6; ++c) out << ' ' << fmt::format("{:.9g}", e.information(r, c));
      out << '\n';
    }
  }
  std::filesystem::rename(tmp, path);
}

}  // namespace liosam
