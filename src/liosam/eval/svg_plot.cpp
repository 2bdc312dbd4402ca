#include "liosam/eval/svg_plot.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <stdexcept>

#include <fmt/format.h>

namespace liosam::eval {
namespace {

constexpr double kWidth = 800.0, kMapHeight = 600.0, kErrHeight = 220.0, kMargin = 50.0;
constexpr std::size_t kMaxVertices = 4000;

std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '&': out += "&amp;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

// Polyline of n points from f(i) -> (x, y) in pixels, thinned to kMaxVertices.
template <typename F>
std::string polyline(std::size_t n, F&& f, const char* colour, double width) {
  const std::size_t step = std::max<std::size_t>(1, (n + kMaxVertices - 1) / kMaxVertices);
  std::string pts;
  for (std::size_t i = 0; i < n; i += step) {
    const auto [x, y] = f(i);
    pts += fmt::format("{:.1f},{:.1f} ", x, y);
  }
  if (n > 0 && (n - 1) % step != 0) {
    const auto [x, y] = f(n - 1);
    pts += fmt::format("{:.1f},{:.1f}", x, y);
  }
  return fmt::format(R"(<polyline fill="none" stroke="{}" stroke-width="{}" points="{}"/>)", colour,
                     width, pts) + "\n";
}

}  // namespace

std::string svgPlot(const Result& r, const std::string& title) {
  const std::size_t n = r.gt_positions.size();
  const double total_h = kMapHeight + kErrHeight + 2 * kMargin + 30;
  std::string s = fmt::format(
      R"(<svg xmlns="http://www.w3.org/2000/svg" width="{:.0f}" height="{:.0f}" font-family="sans-serif" font-size="12">)"
      "\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n",
      kWidth, total_h);
  s += fmt::format(R"(<text x="{:.0f}" y="20" font-size="15">{}</text>)", kMargin, escape(title)) + "\n";
  s += fmt::format(
      R"(<text x="{:.0f}" y="38">ATE rmse {:.3f} m, end-to-end {:.3f} m, drift {:.3f} %, path {:.0f} m</text>)",
      kMargin, r.ate_translation.rmse, r.end_to_end, r.drift_percent, r.path_length) + "\n";
  if (n == 0) return s + "</svg>\n";
  // Top view with equal axis scales.
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  for (const auto* v : {&r.gt_positions, &r.est_positions})
    for (const Vec3& p : *v) {
      x0 = std::min(x0, p.x()); x1 = std::max(x1, p.x());
      y0 = std::min(y0, p.y()); y1 = std::max(y1, p.y());
    }
  const double span = std::max({x1 - x0, y1 - y0, 1e-3});
  const double scale = std::min((kWidth - 2 * kMargin) / span, (kMapHeight - kMargin) / span);
  const double top = kMargin + 10;
  auto map = [&](const Vec3& p) {
    return std::pair<double, double>{kMargin + (p.x() - x0) * scale, top + (y1 - p.y()) * scale};
  };
  s += fmt::format(R"(<rect x="{:.0f}" y="{:.0f}" width="{:.1f}" height="{:.1f}" fill="none" stroke="#ccc"/>)",
                   kMargin, top, span * scale, span * scale) + "\n";
  s += polyline(n, [&](std::size_t i) { return map(r.gt_positions[i]); }, "black", 1.5);
  s += polyline(n, [&](std::size_t i) { return map(r.est_positions[i]); }, "#d62728", 1.0);
  const auto start = map(r.gt_positions.front());
  s += fmt::format(R"(<circle cx="{:.1f}" cy="{:.1f}" r="4" fill="#2ca02c"/>)", start.first, start.second) + "\n";
  s += fmt::format(R"(<text x="{:.0f}" y="{:.0f}">black: ground truth, red: estimate ({} aligned); {:.1f} m across</text>)",
                   kMargin, top + span * scale + 16, toString(r.alignment), span) + "\n";
  // Error over time.
  const double ey = kMapHeight + kMargin + 40, ew = kWidth - 2 * kMargin;
  const double t0 = r.times.front(), dt = std::max(r.times.back() - t0, 1e-9);
  const double emax = std::max(r.ate_translation.max, 1e-9);
  s += fmt::format(R"(<rect x="{:.0f}" y="{:.0f}" width="{:.0f}" height="{:.0f}" fill="none" stroke="#ccc"/>)",
                   kMargin, ey, ew, kErrHeight) + "\n";
  s += polyline(n, [&](std::size_t i) {
    return std::pair<double, double>{kMargin + (r.times[i] - t0) / dt * ew,
                                     ey + kErrHeight * (1.0 - r.errors[i] / emax)};
  }, "#1f77b4", 1.0);
  s += fmt::format(R"(<text x="{:.0f}" y="{:.0f}">translation error [m] over {:.0f} s (max {:.3f} m)</text>)",
                   kMargin, ey + kErrHeight + 16, dt, emax) + "\n";
  s += fmt::format(R"(<text x="{:.0f}" y="{:.0f}" text-anchor="end">{:.3f}</text>)", kMargin - 4, ey + 10, emax) + "\n";
  s += fmt::format(R"(<text x="{:.0f}" y="{:.0f}" text-anchor="end">0</text>)", kMargin - 4, ey + kErrHeight) + "\n";
  return s + "</svg>\n";
}

void writeSvg(const Result& r, const std::string& path, const std::string& title) {
  std::ofstream out(path);
  out << svgPlot(r, title);
  if (!out) throw std::runtime_error("cannot write " + path);
}

}  // namespace liosam::eval
