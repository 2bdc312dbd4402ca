#include "liosam/sim/path.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace liosam::sim {
namespace {
constexpr double kPi = 3.141592653589793;

double wrapAngle(double a) { return std::atan2(std::sin(a), std::cos(a)); }
}  // namespace

void Path::add(double length, double curvature, double speed) {
  if (length <= 1e-9) return;
  Vec2 start = Vec2::Zero();
  double heading = 0.0;
  if (!segments_.empty()) {
    const PathState end = at(total_);
    start = end.xy;
    heading = end.heading;
  }
  segments_.push_back({start, heading, length, curvature, speed});
  starts_.push_back(total_);
  total_ += length;
}

Path Path::polyline(const std::vector<Vec2>& v_in, double corner_radius,
                    const std::vector<double>& speeds, bool closed) {
  if (v_in.size() < 2) throw std::invalid_argument("Path::polyline: needs two vertices");
  if (speeds.empty()) throw std::invalid_argument("Path::polyline: needs a speed");
  std::vector<Vec2> v = v_in;
  const std::size_t n_edges = closed ? v.size() : v.size() - 1;
  auto speed = [&](std::size_t e) { return speeds.size() == 1 ? speeds[0] : speeds.at(e % speeds.size()); };
  auto edge = [&](std::size_t e) { return Vec2(v[(e + 1) % v.size()] - v[e % v.size()]); };
  for (std::size_t e = 0; e < n_edges; ++e)
    if (edge(e).norm() < 1e-9) throw std::invalid_argument("Path::polyline: repeated vertex");
  // Tangent length cut from both edges at each corner; shrink the radius to fit.
  auto cornerTurn = [&](std::size_t e) {  // turn from edge e to edge e+1
    const Vec2 a = edge(e), b = edge(e + 1);
    return wrapAngle(std::atan2(b.y(), b.x()) - std::atan2(a.y(), a.x()));
  };
  const std::size_t n_corners = closed ? n_edges : n_edges - 1;
  std::vector<double> radius(n_corners, corner_radius), cut(n_corners, 0.0);
  for (std::size_t c = 0; c < n_corners; ++c) {
    const double turn = std::abs(cornerTurn(c));
    if (turn < 1e-9) continue;
    const double limit = 0.45 * std::min(edge(c).norm(), edge(c + 1).norm());
    cut[c] = std::min(corner_radius * std::tan(0.5 * turn), limit);
    radius[c] = cut[c] / std::tan(0.5 * turn);
  }
  auto cutBefore = [&](std::size_t e) {  // at the start of edge e
    if (e == 0) return closed ? cut[n_corners - 1] : 0.0;
    return cut[e - 1];
  };
  auto cutAfter = [&](std::size_t e) { return e < n_corners ? cut[e] : 0.0; };

  Path p;
  const Vec2 d0 = edge(0).normalized();
  const double h0 = std::atan2(d0.y(), d0.x());
  // Closed: start halfway along edge 0; open: at vertex 0.
  const double len0 = edge(0).norm();
  const double start_offset = closed ? 0.5 * len0 : 0.0;
  p.segments_.clear();
  Vec2 start = v[0] + start_offset * d0;
  for (std::size_t e = 0; e < n_edges; ++e) {
    const double len = edge(e).norm();
    const double from = (e == 0) ? std::max(start_offset, cutBefore(0)) : cutBefore(e);
    const double straight = len - from - cutAfter(e);
    if (p.segments_.empty()) {
      p.segments_.push_back({start, h0, std::max(straight, 0.0), 0.0, speed(e)});
      p.starts_.push_back(0.0);
      p.total_ = std::max(straight, 0.0);
    } else {
      p.add(straight, 0.0, speed(e));
    }
    if (e < n_corners && cut[e] > 0.0) {
      const double turn = cornerTurn(e);
      p.add(radius[e] * std::abs(turn), (turn > 0 ? 1.0 : -1.0) / radius[e],
            std::min(speed(e), speed(e + 1)));
    }
  }
  if (closed) p.add(start_offset - cutBefore(0), 0.0, speed(0));
  return p;
}

PathState Path::at(double s) const {
  if (segments_.empty()) return {};
  s = std::clamp(s, 0.0, total_);
  const auto it = std::upper_bound(starts_.begin(), starts_.end(), s);
  const std::size_t i = static_cast<std::size_t>(std::max<std::ptrdiff_t>(it - starts_.begin() - 1, 0));
  const Segment& g = segments_[i];
  const double u = std::min(s - starts_[i], g.length);
  PathState st;
  st.curvature = g.curvature;
  st.speed_limit = g.speed;
  if (std::abs(g.curvature) < 1e-12) {
    st.heading = g.heading;
    st.xy = g.start + u * Vec2(std::cos(g.heading), std::sin(g.heading));
  } else {
    const double r = 1.0 / g.curvature;
    st.heading = g.heading + u * g.curvature;
    st.xy = g.start + r * Vec2(std::sin(st.heading) - std::sin(g.heading),
                               -std::cos(st.heading) + std::cos(g.heading));
  }
  return st;
}

TimeLaw::TimeLaw(const Path& path, double t_start, double a_long, double a_lat)
    : t_start_(t_start) {
  const double ds = 0.05;
  const int n = std::max(2, static_cast<int>(std::ceil(path.length() / ds)) + 1);
  const double step = path.length() / (n - 1);
  std::vector<double> v(n);
  for (int i = 0; i < n; ++i) {
    const PathState st = path.at(i * step);
    double lim = st.speed_limit;
    if (std::abs(st.curvature) > 1e-12) lim = std::min(lim, std::sqrt(a_lat / std::abs(st.curvature)));
    v[i] = lim;
  }
  v.front() = v.back() = 0.0;
  for (int i = 1; i < n; ++i) v[i] = std::min(v[i], std::sqrt(v[i - 1] * v[i - 1] + 2.0 * a_long * step));
  for (int i = n - 2; i >= 0; --i) v[i] = std::min(v[i], std::sqrt(v[i + 1] * v[i + 1] + 2.0 * a_long * step));
  s_.resize(n);
  t_.resize(n);
  s_[0] = t_[0] = 0.0;
  for (int i = 1; i < n; ++i) {
    s_[i] = i * step;
    const double vm = 0.5 * (v[i - 1] + v[i]);
    t_[i] = t_[i - 1] + (vm > 1e-9 ? step / vm : 0.0);
  }
  if (path.length() <= 0.0) t_.assign(n, 0.0);
}

double TimeLaw::endTime() const { return t_start_ + (t_.empty() ? 0.0 : t_.back()); }

double TimeLaw::arcLength(double t) const {
  if (s_.empty()) return 0.0;
  const double tl = t - t_start_;
  if (tl <= 0.0) return 0.0;
  if (tl >= t_.back()) return s_.back();
  const auto it = std::upper_bound(t_.begin(), t_.end(), tl);
  const std::size_t i = static_cast<std::size_t>(it - t_.begin());
  const double f = (tl - t_[i - 1]) / std::max(t_[i] - t_[i - 1], 1e-12);
  return s_[i - 1] + f * (s_[i] - s_[i - 1]);
}

}  // namespace liosam::sim
