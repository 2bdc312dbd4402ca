#include "liosam/output/trajectory_file.hpp"

#include <filesystem>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>

namespace liosam {
namespace {

StampedPose parseTum(const std::vector<double>& v) {
  StampedPose s;
  s.t = v[0];
  s.pose.setIdentity();
  s.pose.translation() = Vec3(v[1], v[2], v[3]);
  s.pose.linear() = Quat(v[7], v[4], v[5], v[6]).normalized().toRotationMatrix();
  return s;
}

StampedPose parseKitti(const std::vector<double>& v, double t) {
  StampedPose s;
  s.t = t;
  s.pose.setIdentity();
  Mat3 R;
  R << v[0], v[1], v[2], v[4], v[5], v[6], v[8], v[9], v[10];
  // Re-orthonormalise: KITTI files carry rounded matrices.
  s.pose.linear() = Quat(R).normalized().toRotationMatrix();
  s.pose.translation() = Vec3(v[3], v[7], v[11]);
  return s;
}

std::vector<double> readTimes(const std::string& path) {
  std::vector<double> times;
  std::ifstream in(path + ".times");
  double t;
  while (in >> t) times.push_back(t);
  return times;
}

}  // namespace

Trajectory readTrajectory(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(fmt::format("cannot read trajectory '{}'", path));
  Trajectory out;
  std::vector<double> times;
  bool times_loaded = false;
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ss(line);
    std::vector<double> v;
    double x;
    while (ss >> x) v.push_back(x);
    if (!ss.eof())
      throw std::runtime_error(fmt::format("{}:{}: not a number in '{}'", path, line_no, line));
    if (v.size() == 8) {
      out.push_back(parseTum(v));
    } else if (v.size() == 12) {
      if (!times_loaded) {
        times = readTimes(path);
        times_loaded = true;
      }
      const std::size_t i = out.size();
      out.push_back(parseKitti(v, i < times.size() ? times[i] : static_cast<double>(i)));
    } else {
      throw std::runtime_error(fmt::format(
          "{}:{}: expected 8 (TUM) or 12 (KITTI) columns, got {}", path, line_no, v.size()));
    }
  }
  return out;
}

TrajectoryWriter::TrajectoryWriter(const std::string& path, TrajectoryFormat format)
    : path_(path), format_(format), out_(path, std::ios::trunc) {
  if (!out_) throw std::runtime_error(fmt::format("cannot write trajectory '{}'", path));
  if (format_ == TrajectoryFormat::Kitti) times_.open(path + ".times", std::ios::trunc);
}

void TrajectoryWriter::write(const StampedPose& s) {
  const Vec3 p = s.pose.translation();
  if (format_ == TrajectoryFormat::Tum) {
    const Quat q(s.pose.linear());
    out_ << fmt::format("{:.9f} {:.9g} {:.9g} {:.9g} {:.9g} {:.9g} {:.9g} {:.9g}\n", s.t, p.x(),
                        p.y(), p.z(), q.x(), q.y(), q.z(), q.w());
  } else {
    const Mat3 R = s.pose.linear();
    out_ << fmt::format("{:.9g} {:.9g} {:.9g} {:.9g} {:.9g} {:.9g} {:.9g} {:.9g} {:.9g} {:.9g} {:.9g} {:.9g}\n",
                        R(0, 0), R(0, 1), R(0, 2), p.x(), R(1, 0), R(1, 1), R(1, 2), p.y(),
                        R(2, 0), R(2, 1), R(2, 2), p.z());
    times_ << fmt::format("{:.9f}\n", s.t);
    times_.flush();
  }
  out_.flush();
}

void writeTrajectory(const std::string& path, const Trajectory& trajectory,
                     TrajectoryFormat format) {
  const std::string temporary = path + ".partial";
  {
    TrajectoryWriter writer(temporary, format);
    for (const auto& s : trajectory) writer.write(s);
  }
  std::error_code ec;
  if (format == TrajectoryFormat::Kitti)
    std::filesystem::rename(temporary + ".times", path + ".times", ec);
  if (!ec) std::filesystem::rename(temporary, path, ec);
  if (ec) throw std::runtime_error("cannot replace '" + path + "': " + ec.message());
}

}  // namespace liosam
