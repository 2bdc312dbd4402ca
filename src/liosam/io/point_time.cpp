#include "liosam/io/point_time.hpp"

#include <cmath>

namespace liosam::io {
namespace {

constexpr double kMaxSweepOffset = 1.0;  // s; a sweep's points lie within this of its stamp
constexpr double kEpochThreshold = 1e6;  // s; larger values cannot be offsets

// Largest |v*unit - stamp| over the finite values (0 when there are none).
double maxDeviation(const std::vector<double>& raw, double unit, double stamp) {
  double worst = 0.0;
  for (double v : raw) {
    if (std::isfinite(v)) worst = std::fmax(worst, std::fabs(v * unit - stamp));
  }
  return worst;
}

}  // namespace

PointTimeRule choosePointTimeRule(const std::vector<double>& raw, const std::string& name,
                                  bool floating, double stamp) {
  const double native = floating ? 1.0 : 1e-9;
  const double max_offset = maxDeviation(raw, native, 0.0);
  if (isSweepOffset(max_offset, name)) return {PointTimeKind::Relative, native};
  for (double unit : {native, 1.0, 1e-3, 1e-6, 1e-9}) {
    if (maxDeviation(raw, unit, stamp) <= kMaxSweepOffset) return {PointTimeKind::Absolute, unit};
  }
  if (max_offset < kEpochThreshold) return {PointTimeKind::Relative, native};
  return {PointTimeKind::Absolute, native};
}

bool isSweepOffset(double max_abs, const std::string& name) {
  return max_abs <= kMaxSweepOffset && name != "timestamp";
}

const char* toString(PointTimeKind kind) {
  switch (kind) {
    case PointTimeKind::None: return "none";
    case PointTimeKind::Relative: return "relative";
    case PointTimeKind::Absolute: return "absolute";
  }
  return "unknown";
}

}  // namespace liosam::io
