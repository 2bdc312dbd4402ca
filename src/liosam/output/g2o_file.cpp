#include "liosam/output/g2o_file.hpp"

#include <filesystem>
#include <fstream>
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

}  // namespace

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
